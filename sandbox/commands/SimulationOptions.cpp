#include "sandbox/commands/SimulationOptions.h"

#include <cmath>

#include "physics/scene/SceneLoader.h"
#include "physics/solvers/SolverFactory.h"
#include "sandbox/commands/CommandError.h"
#include "sandbox/commands/Interruption.h"
#include "sandbox/output/NumberFormat.h"
#include "sandbox/commands/SceneCatalog.h"
#include "sandbox/commands/SceneImages.h"

namespace tether::sandbox {

namespace {
constexpr long maxSteps = 1'000'000'000'000L;


void checkRange(const std::optional<double>& value, const char* option, double lo, double hi, bool openBelow = false) {
  if (!value) return;
  const bool below = openBelow ? !(*value > lo) : !(*value >= lo);
  if (below || !(*value <= hi)) {
    usage(std::string(option) + ": expected a number " + (openBelow ? "above " : "from ") + formatNumber(lo) + " to " +
          formatNumber(hi) + ", got " + formatNumber(*value));
  }
}

template <class Integer>
void checkCount(const std::optional<Integer>& value, const char* option, long lo, long hi) {
  if (value && (*value < lo || *value > hi)) {
    usage(std::string(option) + ": expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
          ", got " + std::to_string(*value));
  }
}
}  // namespace

void checkSimulationOptions(const SimulationOptions& o) {
  checkCount(o.steps, "--steps", 0, maxSteps);
  if (o.time && !(*o.time >= 0.0 && std::isfinite(*o.time))) {
    usage("--time: expected a number of seconds >= 0, got " + formatNumber(*o.time));
  }
  if (o.dt && !(*o.dt > 0.0 && std::isfinite(*o.dt))) {
    usage("--dt: expected a positive number of seconds, got " + formatNumber(*o.dt));
  }
  if (o.solver && !makeSolver<2>(*o.solver)) {
    std::string names;
    for (const auto& name : availableSolvers()) names += (names.empty() ? "" : ", ") + name;
    usage("--solver: unknown solver '" + *o.solver + "' (available: " + names + ")");
  }
  checkCount(o.iterations, "--iterations", 1, maxIterations);
  checkCount(o.substeps, "--substeps", 1, maxSubsteps);
  checkCount(o.positionIterations, "--position-iterations", 0, maxPositionIterations);
  checkRange(o.beta, "--beta", 0.0, 1.0);
  checkRange(o.relaxation, "--relaxation", 0.0, 2.0);
  checkRange(o.hertz, "--hertz", 0.0, 1e12, true);
  checkRange(o.dampingRatio, "--damping-ratio", 0.0, 1e6);
  checkRange(o.compliance, "--compliance", 0.0, 1e12);
  checkRange(o.avbdAlpha, "--avbd-alpha", 0.0, 1.0);
  checkRange(o.avbdBeta, "--avbd-beta", 0.0, 1e15);
  checkRange(o.avbdGamma, "--avbd-gamma", 0.0, 1.0);
  if (o.stabilisation && !choiceNamed(*o.stabilisation, stabilisationNames)) {
    usage("--stabilisation: expected " + listOfNames(stabilisationNames, false) + ", got '" + *o.stabilisation + "'");
  }
  if (o.order && !choiceNamed(*o.order, rowOrderNames)) {
    usage("--order: expected " + listOfNames(rowOrderNames, false) + ", got '" + *o.order + "'");
  }
}

template <int D>
WorldSettings<D> overriddenSettings(const WorldSettings<D>& sceneSettings, const SimulationOptions& o) {
  WorldSettings<D> s = sceneSettings;
  SolverSettings& solver = s.solver;
  s.dt = o.dt.value_or(s.dt);
  solver.type = o.solver.value_or(solver.type);
  solver.iterations = o.iterations.value_or(solver.iterations);
  solver.substeps = o.substeps.value_or(solver.substeps);
  solver.beta = o.beta.value_or(solver.beta);
  solver.warmStart = o.warmStart.value_or(solver.warmStart);
  if (o.stabilisation) solver.stabilisation = choiceNamed(*o.stabilisation, stabilisationNames).value_or(solver.stabilisation);
  solver.positionIterations = o.positionIterations.value_or(solver.positionIterations);
  solver.accumulate = o.accumulate.value_or(solver.accumulate);
  solver.projectPositions = o.projectPositions.value_or(solver.projectPositions);
  if (o.order) solver.order = choiceNamed(*o.order, rowOrderNames).value_or(solver.order);
  solver.seed = o.seed.value_or(solver.seed);
  solver.relaxation = o.relaxation.value_or(solver.relaxation);
  solver.hertz = o.hertz.value_or(solver.hertz);
  solver.dampingRatio = o.dampingRatio.value_or(solver.dampingRatio);
  solver.compliance = o.compliance.value_or(solver.compliance);
  solver.avbdAlpha = o.avbdAlpha.value_or(solver.avbdAlpha);
  solver.avbdBeta = o.avbdBeta.value_or(solver.avbdBeta);
  solver.avbdGamma = o.avbdGamma.value_or(solver.avbdGamma);
  return s;
}

long stepsToRun(const SimulationOptions& o, const SceneInfo& info, double dt) {
  if (o.steps) return *o.steps;
  const double duration = o.time.value_or(info.duration.value_or(10.0));
  // Which setting to name when the two do not fit: the option given, else the scene's.
  const std::string durationName = o.time ? "--time" : info.duration ? "the scene's duration" : "the default 10 s run";
  const std::string dtName = o.dt ? "--dt" : "the scene's dt";
  // Whole steps covering the duration (a duration that is a whole number of steps up to
  // round-off, such as 10 s at 1/60 s, is exactly that number).
  const double steps = std::ceil(duration / dt - 1e-9);
  if (!(steps <= double(maxSteps))) {
    throw CommandError(durationName + " (" + formatNumber(duration) + " s) at " + dtName + " (" + formatNumber(dt) +
                           " s) is more than " + std::to_string(maxSteps) + " steps",
                       exitUsage);
  }
  if (duration > 0.0 && steps < 1.0) {
    throw CommandError(dtName + " (" + formatNumber(dt) + " s) is longer than " + durationName + " (" +
                           formatNumber(duration) + " s): not one step would run",
                       exitUsage);
  }
  return std::max(0L, long(steps));
}

Scene loadSceneFile(const std::string& sceneArgument) {
  const std::string path = resolveScenePath(sceneArgument);
  return loadScene(readTextFile(path), path, imagesBesideScene(path));
}

void applySimulationOptions(Scene& scene, const SimulationOptions& options) {
  std::visit([&](auto& world) { world.setSettings(overriddenSettings(world.settings(), options)); }, scene.world);
}

Scene loadSceneWithOptions(const std::string& sceneArgument, const SimulationOptions& options) {
  Scene scene = [&] {
    try {
      return loadSceneFile(sceneArgument);
    } catch (const SceneError& e) {
      throw CommandError(e.what());
    }
  }();
  applySimulationOptions(scene, options);
  return scene;
}

template <int D>
void checkRunWork(const World<D>& world, long steps, const char* overrideOption) {
  const SolverSettings& s = world.settings().solver;
  double rows = 0.0;
  for (const auto& constraint : world.constraints()) rows += constraint->rowCount();
  const double iterations =
      s.iterations + world.solver().relaxIterations(s) + world.solver().positionIterations(s);
  const double work = double(steps) * s.substeps * iterations * std::max(rows, 1.0);
  if (work > maxRunWork) {
    throw CommandError("this run would do " + formatNumber(std::round(work)) +
                           " row-iterations (steps x substeps x iterations x rows), more than the " +
                           formatNumber(maxRunWork) + " a run may do, which takes minutes; shorten it, or give " +
                           overrideOption + " to run it anyway",
                       exitUsage);
  }
}

template <int D>
void stepChecked(World<D>& world) {
  throwIfInterrupted();
  world.step();
  if (!world.isFinite()) {
    throw CommandError("the simulation diverged: a body's state is not finite after step " +
                           std::to_string(world.stepCount()) + " (t = " + formatNumber(world.time()) +
                           " s); no output written",
                       exitDiverged);
  }
}

template void stepChecked<2>(World<2>&);
template void stepChecked<3>(World<3>&);
template void checkRunWork<2>(const World<2>&, long, const char*);
template void checkRunWork<3>(const World<3>&, long, const char*);
template WorldSettings<2> overriddenSettings<2>(const WorldSettings<2>&, const SimulationOptions&);
template WorldSettings<3> overriddenSettings<3>(const WorldSettings<3>&, const SimulationOptions&);

}  // namespace tether::sandbox
