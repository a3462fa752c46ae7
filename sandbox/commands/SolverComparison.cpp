#include "sandbox/commands/SolverComparison.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "physics/world/Measures.h"

namespace tether::sandbox {

std::vector<SolverRunSummary> compareSolvers(const std::string& sceneArgument, const SimulationOptions& simulation,
                                             const std::vector<std::string>& solvers) {
  std::vector<SolverRunSummary> summaries;
  for (const std::string& solver : solvers) {
    SimulationOptions options = simulation;
    options.solver = solver;
    Scene scene = loadSceneWithOptions(sceneArgument, options);  // checks the name
    SolverRunSummary summary;
    summary.solver = solver;
    std::visit(
        [&](auto& world) {
          const long steps = stepsToRun(options, scene.info, world.settings().dt);
          const double energy0 = kineticEnergy(world) + potentialEnergy(world);
          const auto start = std::chrono::steady_clock::now();
          double measuring = 0.0;  // time spent in the error measure, not the solver's
          for (long i = 0; i < steps; ++i) {
            world.step();
            if (!world.isFinite()) {
              summary.diverged = true;
              summary.divergedAtStep = world.stepCount();
              break;
            }
            const auto before = std::chrono::steady_clock::now();
            summary.maxError = std::max(summary.maxError, constraintErrors(world).max);
            measuring += std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
          }
          const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          summary.microsecondsPerStep = (seconds - measuring) * 1e6 / double(std::max(world.stepCount(), 1L));
          if (!summary.diverged) {
            summary.finalRmsError = constraintErrors(world).rms;
            const double energy = kineticEnergy(world) + potentialEnergy(world);
            summary.energyChange = energy - energy0;
          }
        },
        scene.world);
    summaries.push_back(summary);
  }
  return summaries;
}

std::string comparisonTable(const std::string& sceneName, const std::vector<SolverRunSummary>& rows) {
  std::ostringstream out;
  out << sceneName << "\n\n| solver | max \\|C\\| over the run | rms \\|C\\| at the end | energy E_end - E_0 (J) | us per step |\n"
      << "|---|---|---|---|---|\n";
  char line[256];
  for (const SolverRunSummary& r : rows) {
    if (r.diverged) {
      std::snprintf(line, sizeof line, "| %s | diverged at step %ld | | | %.3g |\n", r.solver.c_str(), r.divergedAtStep,
                    r.microsecondsPerStep);
    } else {
      std::snprintf(line, sizeof line, "| %s | %.3g | %.3g | %+.3g | %.3g |\n", r.solver.c_str(), r.maxError,
                    r.finalRmsError, r.energyChange, r.microsecondsPerStep);
    }
    out << line;
  }
  return out.str();
}

}  // namespace tether::sandbox
