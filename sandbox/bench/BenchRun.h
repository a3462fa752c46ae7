#pragma once
// One line of the bench: a case, a contender, an effort; run, measured, timed.
//
// Measured on the mirror (a Tether world of the same scene the engine's state is copied
// into after every step), by the same code for every engine:
//   joint error      Tether's error of each constraint: |pA - pB| for a pin, |d - L| for a
//                    rod, the violation of a rope or a limit (springs stretch: no error);
//                    the largest at the end and the largest over the run, rms at the end
//   equilibrium      the largest distance of a body from its exact rest position at the end
//   energy drift     (E - E_0) / max(|E_0|, the largest kinetic energy of the run), at the
//                    end and the largest in size over the run
//   blew up          a state that is not finite, or a body faster than 400 m/s (the run
//                    stops there)
// Timed: whole steps, the median of repeated runs (each from the start), with nothing
// else in the loop; the solver's part from a profiled run (Tether: a separate one, or for
// a configuration that takes long, its one timed run) or the peer's own timers.

#include <string>

#include "sandbox/bench/BenchCases.h"
#include "sandbox/bench/Contenders.h"

namespace tether::sandbox {

struct BenchLimits {
  int repeats = 3;             // timed runs, at most
  double repeatSeconds = 1.5;  // no further timed run once this much time is spent on them
  // Configurations whose estimated work (steps x substeps x rows x iterations) exceeds
  // this are not run: status over_budget.
  double workBudget = 1.5e8;
  double runSeconds = 40.0;  // a measured run that takes longer is stopped: over_budget
};

struct BenchResult {
  std::string caseId, contender, engine, solver, effortLabel, note;
  Effort effort;
  // ok, blew_up (measured up to the step it blew up in), over_budget, unsupported, not_built
  std::string status = "ok";
  double dt = 0.0;
  long steps = 0;         // steps run (up to a blow-up)
  long blewUpAtStep = -1;
  int bodies = 0, rows = 0;  // rows: the joints' rows as Tether counts them
  int repeats = 0;
  double usPerStep = 0.0, usPerStepMin = 0.0;  // median and fastest of the timed runs
  double solverUsPerStep = 0.0, velocityUsPerStep = 0.0, nsPerRowIteration = 0.0;
  double maxJointErrorEnd = 0.0, rmsJointErrorEnd = 0.0, maxJointErrorRun = 0.0;
  double equilibriumError = -1.0;  // -1: no reference
  double energyDriftEnd = 0.0, energyDriftMax = 0.0;
};

// sceneText: the case's scene file as the bench wrote it; sceneLabel names it in errors.
BenchResult runBenchmark(const BenchCase& benchCase, const std::string& sceneText, const std::string& sceneLabel,
                         const Contender& contender, const Effort& effort, const BenchLimits& limits);

// The value a case ranks configurations by (its metric), for a measured result.
double rankedError(const BenchCase& benchCase, const BenchResult& result);

// Work the bench estimates a configuration to be (see BenchLimits::workBudget).
double estimatedWork(const Contender& contender, const Effort& effort, long steps, int rows);

}  // namespace tether::sandbox
