#include "sandbox/RunCommand.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "physics/scene/SceneLoader.h"
#include "physics/solvers/SolverFactory.h"
#include "physics/world/Measures.h"
#include "sandbox/CommandError.h"
#include "sandbox/MetricsWriter.h"
#include "sandbox/NumberFormat.h"
#include "sandbox/OutputFile.h"
#include "sandbox/SceneCatalog.h"
#include "sandbox/StateWriter.h"

namespace tether::sandbox {

namespace fs = std::filesystem;

namespace {

constexpr long maxSteps = 1'000'000'000'000L;

// Options that cannot work together or are not built yet, before anything is loaded.
void checkOptions(const RunOptions& options) {
  if (!options.trace.empty()) {
    throw CommandError("--trace: the solver trace is not yet available");
  }
  if (!options.frames.empty()) {
    throw CommandError("--frames: rendering frames is not yet available (no renderer yet)");
  }
  if (!options.video.empty()) {
    throw CommandError("--video: rendering video is not yet available (no renderer yet)");
  }
  std::error_code ec;
  if (!options.stateOut.empty() && !options.metrics.empty() &&
      fs::weakly_canonical(options.stateOut, ec) == fs::weakly_canonical(options.metrics, ec)) {
    throw CommandError("--state-out and --metrics name the same file '" + options.stateOut + "'");
  }
}

// The scene's settings with the command line's overrides, checked.
template <int D>
WorldSettings<D> overriddenSettings(const WorldSettings<D>& sceneSettings, const RunOptions& o) {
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
  if (o.beta) {
    if (!(*o.beta >= 0.0 && *o.beta <= 1.0)) {
      throw CommandError("--beta: expected a number from 0 to 1, got " + formatNumber(*o.beta));
    }
    s.solver.beta = *o.beta;
  }
  if (o.warmStart) s.solver.warmStart = *o.warmStart == "on";
  return s;
}

long stepsToRun(const RunOptions& o, const SceneInfo& info, double dt) {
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

template <int D>
int runWorld(World<D>& world, const SceneInfo& info, const RunOptions& options) {
  world.setSettings(overriddenSettings(world.settings(), options));
  const long steps = stepsToRun(options, info, world.settings().dt);

  std::unique_ptr<OutputFile> state, metrics;
  if (!options.stateOut.empty()) state = std::make_unique<OutputFile>(options.stateOut, "state");
  if (!options.metrics.empty()) metrics = std::make_unique<OutputFile>(options.metrics, "metrics");

  if (metrics) {
    writeMetricsHeader(metrics->stream());
    writeMetricsLine(metrics->stream(), world);
  }
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i < steps; ++i) {
    world.step();
    if (!world.isFinite()) {
      throw CommandError("the simulation diverged: a body's state is not finite after step " +
                             std::to_string(world.stepCount()) + " (t = " +
                             formatNumber(world.time()) + " s); no output written",
                         exitDiverged);
    }
    if (metrics) writeMetricsLine(metrics->stream(), world);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (state) {
    writeState(state->stream(), info, world);
    state->commit();
  }
  if (metrics) metrics->commit();

  const ConstraintErrorSummary errors = constraintErrors(world);
  const auto& s = world.settings();
  std::cout << info.name << ": " << steps << " steps of " << formatNumber(s.dt) << " s (t = "
            << formatNumber(world.time()) << " s), " << s.solver.type << " x"
            << s.solver.iterations << " iterations, " << s.solver.substeps << " substep(s), beta "
            << formatNumber(s.solver.beta) << ", warm start " << (s.solver.warmStart ? "on" : "off")
            << "\n  max |C| " << formatNumber(errors.max) << ", rms |C| " << formatNumber(errors.rms)
            << ", energy " << formatNumber(kineticEnergy(world) + potentialEnergy(world)) << " J, "
            << formatNumber(seconds * 1e6 / double(std::max(steps, 1L))) << " us per step\n";
  if (state) std::cout << "  state written to " << state->path() << '\n';
  if (metrics) std::cout << "  metrics written to " << metrics->path() << '\n';
  return exitOk;
}

}  // namespace

int runCommand(const RunOptions& options) {
  checkOptions(options);
  const std::string path = resolveScenePath(options.scene);
  Scene scene = [&] {
    try {
      return loadScene(readTextFile(path), path);
    } catch (const SceneError& e) {
      throw CommandError(e.what());
    }
  }();
  return std::visit([&](auto& world) { return runWorld(world, scene.info, options); }, scene.world);
}

}  // namespace tether::sandbox
