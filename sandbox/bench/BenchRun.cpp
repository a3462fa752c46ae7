#include "sandbox/bench/BenchRun.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "physics/scene/SceneLoader.h"
#include "physics/world/Measures.h"
#include "sandbox/commands/Interruption.h"
#include "sandbox/commands/SimulationOptions.h"
#include "sandbox/bench/BenchSimulation.h"

namespace tether::sandbox {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double blowUpSpeed = 400.0;  // m/s (the joint grid's criterion in the hard-case list)

template <int D>
World<D> freshWorld(const std::string& text, const std::string& label) {
  Scene scene = loadScene(text, label);
  return std::move(std::get<World<D>>(scene.world));
}

template <int D>
Eigen::Vector3d asVector3(const typename Space<D>::Vec& v) {
  if constexpr (D == 2) return {v.x(), v.y(), 0.0};
  else return v;
}

template <int D>
bool blewUp(const World<D>& world) {
  if (!world.isFinite()) return true;
  for (const Body<D>& body : world.bodies()) {
    if (body.linearVelocity.norm() > blowUpSpeed) return true;
  }
  return false;
}

template <int D>
int jointRows(const World<D>& world) {
  int rows = 0;
  for (const auto& constraint : world.constraints()) rows += constraint->rowCount();
  return rows;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

template <int D>
void run(const BenchCase& benchCase, const std::string& text, const std::string& label, const Contender& contender,
         const Effort& effort, const BenchLimits& limits, BenchResult& result) {
  Scene scene = loadScene(text, label);
  World<D>& mirror = std::get<World<D>>(scene.world);
  result.dt = mirror.settings().dt;
  result.bodies = int(mirror.bodies().size());
  result.rows = jointRows(mirror);
  // As many steps as `sandbox run` takes for the scene's duration.
  const long steps = stepsToRun(SimulationOptions{}, scene.info, result.dt);
  if (estimatedWork(contender, effort, steps, result.rows) > limits.workBudget) {
    result.status = "over_budget";
    result.note = "estimated work above the bench's budget";
    return;
  }

  // The reference rest positions, and the energy at the start.
  std::vector<Eigen::Vector3d> rest = benchCase.equilibrium;
  if (rest.empty() && benchCase.startsAtEquilibrium) {
    for (const Body<D>& body : mirror.bodies()) rest.push_back(asVector3<D>(body.position));
  }
  const double energy0 = kineticEnergy(mirror) + potentialEnergy(mirror);
  double largestKinetic = kineticEnergy(mirror), largestEnergyChange = 0.0;

  // The measured run.
  std::unique_ptr<BenchSimulation<D>> simulation;
  try {
    simulation = makeSimulation<D>(contender, effort, freshWorld<D>(text, label));
  } catch (const Unsupported& e) {
    result.status = contenderBuilt(contender) ? "unsupported" : "not_built";
    result.note = e.what();
    return;
  }
  long done = 0;
  const auto measuredStart = Clock::now();
  for (; done < steps; ++done) {
    // A safety net behind the work estimate: an engine far slower than estimated.
    if (done % 16 == 0) throwIfInterrupted();
    if (done % 16 == 0 && std::chrono::duration<double>(Clock::now() - measuredStart).count() > limits.runSeconds) {
      result.status = "over_budget";
      result.note = "the measured run took over " + std::to_string(int(limits.runSeconds)) + " s";
      return;
    }
    simulation->step();
    simulation->copyState(mirror);
    if (blewUp(mirror)) {
      result.status = "blew_up";
      result.blewUpAtStep = done + 1;
      break;
    }
    const ConstraintErrorSummary errors = constraintErrors(mirror);
    result.maxJointErrorRun = std::max(result.maxJointErrorRun, errors.max);
    result.maxJointErrorEnd = errors.max;
    result.rmsJointErrorEnd = errors.rms;
    const double kinetic = kineticEnergy(mirror);
    largestKinetic = std::max(largestKinetic, kinetic);
    const double change = kinetic + potentialEnergy(mirror) - energy0;
    largestEnergyChange = std::max(largestEnergyChange, std::abs(change));
    result.energyDriftEnd = change;
  }
  const double measuredSeconds = std::chrono::duration<double>(Clock::now() - measuredStart).count();
  const double energyScale = std::max({std::abs(energy0), largestKinetic, 1e-300});
  result.energyDriftEnd /= energyScale;
  result.energyDriftMax = largestEnergyChange / energyScale;
  if (!rest.empty() && result.status == "ok") {
    result.equilibriumError = 0.0;
    const auto bodies = mirror.bodies();
    for (size_t i = 0; i < bodies.size() && i < rest.size(); ++i) {
      if (bodies[i].isStatic()) continue;
      result.equilibriumError = std::max(result.equilibriumError, (asVector3<D>(bodies[i].position) - rest[i]).norm());
    }
  }
  result.steps = done;
  const long timedSteps = std::max(done, 1L);

  // The timed runs: the same steps, nothing else in the loop. A configuration whose
  // measured run took long gets one timed run, profiled (a few clock reads per substep
  // are nothing beside it); the others a separate profiled run after theirs.
  const bool slow = measuredSeconds > limits.repeatSeconds / 2.0;
  std::vector<double> perStep, solverPerStep, velocityPerStep;
  double spent = 0.0;
  while (int(perStep.size()) < (slow ? 1 : std::max(limits.repeats, 1)) &&
         (perStep.empty() || spent < limits.repeatSeconds)) {
    auto timed = makeSimulation<D>(contender, effort, freshWorld<D>(text, label));
    timed->setProfiling(slow);
    const auto start = Clock::now();
    for (long i = 0; i < timedSteps; ++i) timed->step();
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    spent += seconds;
    perStep.push_back(seconds / double(timedSteps));
    const SolverSeconds solver = timed->solverSeconds();  // the peers' own timers
    solverPerStep.push_back(solver.solver / double(timedSteps));
    velocityPerStep.push_back(solver.velocity / double(timedSteps));
  }
  result.repeats = int(perStep.size());
  result.usPerStep = 1e6 * median(perStep);
  result.usPerStepMin = 1e6 * *std::min_element(perStep.begin(), perStep.end());
  if (!contender.peer && !slow) {  // Tether's solver part: one more run, stepped phase by phase
    auto profiled = makeSimulation<D>(contender, effort, freshWorld<D>(text, label));
    profiled->setProfiling(true);
    for (long i = 0; i < timedSteps; ++i) profiled->step();
    solverPerStep = {profiled->solverSeconds().solver / double(timedSteps)};
    velocityPerStep = {profiled->solverSeconds().velocity / double(timedSteps)};
  }
  result.solverUsPerStep = 1e6 * median(solverPerStep);
  result.velocityUsPerStep = 1e6 * median(velocityPerStep);
  const double rowIterations = double(result.rows) * effort.iterations * effort.substeps;
  result.nsPerRowIteration = rowIterations > 0.0 ? 1e3 * result.velocityUsPerStep / rowIterations : 0.0;
}

}  // namespace

// In units of one of Tether's row-iterations (about 15 ns here), from each engine's
// measured cost: Box2D takes about half as long per row and iteration, Bullet's
// sequential impulse about 6 times as long, its multibody about 25 times per row and
// substep (its forward dynamics), its MLCP a dense solve in the rows.
double estimatedWork(const Contender& contender, const Effort& effort, long steps, int rows) {
  double perSubstep = double(rows) * (effort.iterations + effort.positionIterations + 2);
  if (contender.id == "box2d") perSubstep *= 0.5;
  if (contender.id == "bullet-si") perSubstep *= 6.0;
  if (contender.id == "bullet-multibody") perSubstep = 25.0 * rows * 3;
  if (contender.id == "bullet-mlcp") perSubstep = double(rows) * rows * rows / 20.0;
  return double(steps) * effort.substeps * perSubstep;
}

BenchResult runBenchmark(const BenchCase& benchCase, const std::string& sceneText, const std::string& sceneLabel,
                         const Contender& contender, const Effort& effort, const BenchLimits& limits) {
  BenchResult result;
  result.caseId = benchCase.id;
  result.contender = contender.id;
  result.engine = contender.engine;
  result.solver = contender.solver;
  result.effort = effort;
  result.effortLabel = effortLabel(contender, effort);
  if (benchCase.scene.value("dimension", 2) == 3) {
    run<3>(benchCase, sceneText, sceneLabel, contender, effort, limits, result);
  } else {
    run<2>(benchCase, sceneText, sceneLabel, contender, effort, limits, result);
  }
  return result;
}

double rankedError(const BenchCase& benchCase, const BenchResult& result) {
  switch (benchCase.metric) {
    case BenchMetric::JointErrorOverRun: return result.maxJointErrorRun;
    case BenchMetric::JointErrorAtEnd: return result.maxJointErrorEnd;
    case BenchMetric::EnergyDrift: return result.energyDriftMax;
    case BenchMetric::EquilibriumAtEnd: return result.equilibriumError;
  }
  return result.maxJointErrorRun;
}

}  // namespace tether::sandbox
