#pragma once
// `sandbox run SCENE [options]`: simulate headless, write state and metrics.

#include <optional>
#include <string>

namespace tether::sandbox {

struct RunOptions {
  std::string scene;
  std::optional<long> steps;
  std::optional<double> time;
  std::optional<double> dt;
  std::optional<std::string> solver;
  std::optional<int> iterations;
  std::optional<int> substeps;
  std::optional<double> beta;
  std::optional<std::string> warmStart;  // "on" or "off"
  std::string stateOut;
  std::string metrics;
  std::string trace;   // not yet available
  std::string frames;  // not yet available
  std::string video;   // not yet available
};

// Returns the exit status; throws CommandError for bad input.
int runCommand(const RunOptions& options);

}  // namespace tether::sandbox
