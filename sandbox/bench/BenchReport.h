#pragma once
// What `sandbox bench` writes: bench.csv (one line per scene, contender and effort),
// scaling.csv (cost against chain length), and summary.md (per scene, the cheapest
// configuration of each contender that reaches 1 cm, 1 mm and 1e-6 m, against Box2D).

#include <ostream>
#include <string>
#include <vector>

#include "sandbox/bench/BenchCases.h"
#include "sandbox/bench/BenchRun.h"

namespace tether::sandbox {

struct ScalingResult {
  std::string contender, engine, effortLabel, status = "ok", note;
  int links = 0;
  long steps = 0;
  double usPerStep = 0.0;
};

// Where and how the numbers were made, for the summary's head.
struct BenchMachine {
  std::string cpu, compiler, buildType, pinnedTo, command, date;
  std::vector<std::string> peers;  // "box2d 2.4.1: built", "bullet ...: not built (install ...)"
};

void writeBenchCsv(std::ostream& out, const std::vector<BenchCase>& cases, const std::vector<BenchResult>& results);
void writeScalingCsv(std::ostream& out, const std::vector<ScalingResult>& results);

// The least-squares slope of log(time) against log(links): cost ~ links^exponent.
double fittedExponent(const std::vector<ScalingResult>& results, const std::string& contender);

void writeSummary(std::ostream& out, const BenchMachine& machine, const std::vector<BenchCase>& cases,
                  const std::vector<BenchResult>& results, const std::vector<ScalingResult>& scaling);

// The command line that repeats a Tether line of the CSV with `sandbox run`.
std::string runCommandFor(const BenchResult& result, const std::string& scenePath);

}  // namespace tether::sandbox
