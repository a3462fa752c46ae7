#pragma once
// `sandbox run SCENE --compare SOLVERS`: the same scene, the same settings otherwise,
// under each solver in turn, and a Markdown table of what each reached: the largest
// |C| over the run, rms |C| at the end, the change of energy E_end - E_0, and the time
// per step (the error measure excluded).

#include <string>
#include <vector>

#include "sandbox/commands/SimulationOptions.h"

namespace tether::sandbox {

struct SolverRunSummary {
  std::string solver;
  bool diverged = false;
  long divergedAtStep = 0;
  double maxError = 0.0;     // over every step of the run
  double finalRmsError = 0.0;
  double energyChange = 0.0;  // E_end - E_0, joules (damping and Baumgarte both change it)
  double microsecondsPerStep = 0.0;
};

// Throws CommandError for an unknown solver name.
std::vector<SolverRunSummary> compareSolvers(const std::string& scene, const SimulationOptions& simulation,
                                             const std::vector<std::string>& solvers);

std::string comparisonTable(const std::string& sceneName, const std::vector<SolverRunSummary>& rows);

}  // namespace tether::sandbox
