#include "sandbox/SimulationOptions.h"

#include <CLI/CLI.hpp>

#include <cmath>

#include "physics/scene/SceneLoader.h"
#include "physics/solvers/SolverFactory.h"
#include "sandbox/CommandError.h"
#include "sandbox/NumberFormat.h"
#include "sandbox/SceneCatalog.h"
#include "sandbox/SceneImages.h"

namespace tether::sandbox {

namespace {
constexpr long maxSteps = 1'000'000'000'000L;
}

void addSimulationOptions(CLI::App& command, SimulationOptions& o, bool withDuration) {
  if (withDuration) {
    auto* steps = command.add_option("--steps", o.steps, "Number of steps");
    command.add_option("--time", o.time, "Simulated seconds")->excludes(steps);
  }
  command.add_option("--dt", o.dt, "Time step, seconds");
  command.add_option("--solver", o.solver, "gauss-seidel, jacobi, soft-step, xpbd, position-projection, direct, tutorial");
  command.add_option("--iterations", o.iterations, "Solver iterations per substep");
  command.add_option("--substeps", o.substeps, "Substeps per step");
  command.add_option("--beta", o.beta, "Baumgarte factor, 0 to 1");
  command.add_option("--warm-start", o.warmStart, "on or off")->check(CLI::IsMember({"on", "off"}));
  command.add_option("--stabilisation,--stabilization", o.stabilisation, "baumgarte, none or position")
      ->check(CLI::IsMember({"baumgarte", "none", "position"}));
  command.add_option("--position-iterations", o.positionIterations, "Position iterations (position projection)");
  command.add_option("--accumulate", o.accumulate, "Clamp the accumulated impulse: on or off")
      ->check(CLI::IsMember({"on", "off"}));
  command.add_option("--order", o.order, "Gauss-Seidel row order: forward, reverse or shuffled")
      ->check(CLI::IsMember({"forward", "reverse", "shuffled"}));
  command.add_option("--seed", o.seed, "Seed of the shuffled order");
  command.add_option("--relaxation", o.relaxation, "Jacobi relaxation omega, 0 to 2");
  command.add_option("--hertz", o.hertz, "Soft step: stiffness in hertz");
  command.add_option("--damping-ratio", o.dampingRatio, "Soft step: damping ratio");
  command.add_option("--compliance", o.compliance, "XPBD compliance, metres per newton");
}

template <int D>
WorldSettings<D> overriddenSettings(const WorldSettings<D>& sceneSettings, const SimulationOptions& o) {
  WorldSettings<D> s = sceneSettings;
  if (o.dt) {
    if (!(*o.dt > 0.0) || !std::isfinite(*o.dt)) {
      throw CommandError("--dt: expected a positive number of seconds, got " + formatNumber(*o.dt));
    }
    s.dt = *o.dt;
  }
  if (o.solver) {
    if (!makeSolver<D>(*o.solver)) {
      std::string names;
      for (const auto& name : availableSolvers()) names += (names.empty() ? "" : ", ") + name;
      throw CommandError("--solver: unknown or not yet available solver '" + *o.solver +
                         "' (available: " + names + ")");
    }
    s.solver.type = *o.solver;
  }
  if (o.iterations) {
    if (*o.iterations < 0) throw CommandError("--iterations: expected a whole number >= 0");
    s.solver.iterations = *o.iterations;
  }
  if (o.substeps) {
    if (*o.substeps < 1) throw CommandError("--substeps: expected a whole number >= 1");
    s.solver.substeps = *o.substeps;
  }
  // A number option within [lo, hi], or the current value when it is not given.
  auto checked = [](std::optional<double> value, const char* option, double lo, double hi, double current) {
    if (!value) return current;
    if (!(*value >= lo && *value <= hi)) {
      throw CommandError(std::string(option) + ": expected a number from " + formatNumber(lo) + " to " +
                         formatNumber(hi) + ", got " + formatNumber(*value));
    }
    return *value;
  };
  s.solver.beta = checked(o.beta, "--beta", 0.0, 1.0, s.solver.beta);
  if (o.warmStart) s.solver.warmStart = *o.warmStart == "on";
  if (o.stabilisation) s.solver.stabilisation = *o.stabilisation;
  if (o.positionIterations) {
    if (*o.positionIterations < 0) throw CommandError("--position-iterations: expected a whole number >= 0");
    s.solver.positionIterations = *o.positionIterations;
  }
  if (o.accumulate) s.solver.accumulate = *o.accumulate == "on";
  if (o.order) s.solver.order = *o.order;
  if (o.seed) s.solver.seed = *o.seed;
  s.solver.relaxation = checked(o.relaxation, "--relaxation", 0.0, 2.0, s.solver.relaxation);
  s.solver.hertz = checked(o.hertz, "--hertz", 1e-6, 1e12, s.solver.hertz);
  s.solver.dampingRatio = checked(o.dampingRatio, "--damping-ratio", 0.0, 1e6, s.solver.dampingRatio);
  s.solver.compliance = checked(o.compliance, "--compliance", 0.0, 1e12, s.solver.compliance);
  return s;
}

long stepsToRun(const SimulationOptions& o, const SceneInfo& info, double dt) {
  if (o.steps) {
    if (*o.steps < 0) throw CommandError("--steps: expected a whole number >= 0");
    return *o.steps;
  }
  double duration = info.duration.value_or(10.0);
  if (o.time) {
    if (!(*o.time >= 0.0) || !std::isfinite(*o.time)) {
      throw CommandError("--time: expected a number of seconds >= 0, got " + formatNumber(*o.time));
    }
    duration = *o.time;
  }
  // Whole steps covering the duration (a duration that is a whole number of steps up to
  // round-off, such as 10 s at 1/60 s, is exactly that number).
  const double steps = std::ceil(duration / dt - 1e-9);
  if (!(steps <= double(maxSteps))) {
    throw CommandError("--time: " + formatNumber(duration) + " s at dt " + formatNumber(dt) +
                       " s is more than " + std::to_string(maxSteps) + " steps");
  }
  return std::max(0L, long(steps));
}

Scene loadSceneWithOptions(const std::string& sceneArgument, const SimulationOptions& options) {
  const std::string path = resolveScenePath(sceneArgument);
  Scene scene = [&] {
    try {
      return loadScene(readTextFile(path), path, imagesBesideScene(path));
    } catch (const SceneError& e) {
      throw CommandError(e.what());
    }
  }();
  std::visit([&](auto& world) { world.setSettings(overriddenSettings(world.settings(), options)); }, scene.world);
  return scene;
}

template <int D>
void stepChecked(World<D>& world) {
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
template WorldSettings<2> overriddenSettings<2>(const WorldSettings<2>&, const SimulationOptions&);
template WorldSettings<3> overriddenSettings<3>(const WorldSettings<3>&, const SimulationOptions&);

}  // namespace tether::sandbox
