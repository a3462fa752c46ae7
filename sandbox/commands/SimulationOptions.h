#pragma once
// The options every command that simulates shares (run, snapshot, view, and the Python
// module): the solver settings that override the scene file's, and how long to simulate.
// They are checked once, by checkSimulationOptions, when they are read (the command
// line, Python's keyword arguments); the functions below apply them.

#include <optional>
#include <string>

#include "physics/scene/Scene.h"

namespace tether::sandbox {

struct SimulationOptions {
  std::optional<long> steps;
  std::optional<double> time;
  std::optional<double> dt;
  std::optional<std::string> solver;
  std::optional<int> iterations;
  std::optional<int> substeps;
  std::optional<double> beta;
  std::optional<bool> warmStart;
  std::optional<std::string> stabilisation;  // baumgarte, none, position or split
  std::optional<int> positionIterations;
  std::optional<bool> accumulate;
  std::optional<bool> projectPositions;  // direct solver
  std::optional<std::string> order;  // forward, reverse, shuffled or colour
  std::optional<unsigned> seed;
  std::optional<double> relaxation;
  std::optional<double> hertz;
  std::optional<double> dampingRatio;
  std::optional<double> compliance;
  std::optional<double> avbdAlpha;
  std::optional<double> avbdBeta;
  std::optional<double> avbdGamma;
};

// Every given value within its range, named as on the command line (--iterations: ...).
// Throws CommandError with the usage exit status.
void checkSimulationOptions(const SimulationOptions& options);

// The scene's settings with the overrides applied.
template <int D>
WorldSettings<D> overriddenSettings(const WorldSettings<D>& sceneSettings, const SimulationOptions& options);

// The number of steps to simulate: steps, else time (or the scene's duration, else 10 s)
// in whole steps of dt. Throws CommandError when that is no step at all for a positive
// duration (dt longer than the run) or more steps than a run may take.
long stepsToRun(const SimulationOptions& options, const SceneInfo& info, double dt);

// Loads SCENE (a path or a built-in name) with the overrides applied. Throws CommandError.
Scene loadSceneWithOptions(const std::string& scene, const SimulationOptions& options);

// The two halves of loadSceneWithOptions, for a caller that keeps a SceneError's file
// and field (the Python module). Throws CommandError when SCENE names no readable file
// and SceneError for what is wrong inside it.
Scene loadSceneFile(const std::string& scene);
// The options applied to the scene's settings (checked already: checkSimulationOptions).
void applySimulationOptions(Scene& scene, const SimulationOptions& options);

// The most work a run may do without --allow-long-run: row-iterations (steps x substeps x
// iterations x rows), a few minutes at tens of nanoseconds each.
constexpr double maxRunWork = 2e10;

// Throws CommandError when `steps` steps of the world would do more than maxRunWork.
template <int D>
void checkRunWork(const World<D>& world, long steps, const char* overrideOption);

// One step, and a CommandError (exit status 3) if it left a body's state non-finite;
// also where a command notices SIGINT, SIGTERM or SIGHUP (Interruption.h).
template <int D>
void stepChecked(World<D>& world);

}  // namespace tether::sandbox
