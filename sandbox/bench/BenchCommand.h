#pragma once
// `sandbox bench`: speed against error. Every contender (Tether's solvers, Box2D, Bullet)
// over a sweep of effort on every bench case, then the cost of a chain against its
// length; writes DIR/bench.csv, DIR/scaling.csv, DIR/summary.md, DIR/plots/*.png and the
// scene files it ran (DIR/scenes/*.json).

#include <string>

namespace tether::sandbox {

// As the command line gives them, checked (CommandLine.cpp); the scene and solver
// names are checked against the catalogue when the bench starts.
struct BenchOptions {
  bool quick = false;
  bool list = false;
  std::string out = "bench_results";
  std::string scenes;   // ids, comma separated; empty: all (with --quick, the quick ones)
  std::string solvers;  // contender ids; empty: all
  int repeats = 3;
  std::string scaling = "on";
};

int benchCommand(const BenchOptions& options, const std::string& commandLine);

}  // namespace tether::sandbox
