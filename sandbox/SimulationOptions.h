#pragma once
// The options every command that simulates shares (run, snapshot, view): the solver
// settings that override the scene file's, and how long to simulate.

#include <optional>
#include <string>

#include "physics/scene/Scene.h"

namespace CLI {
class App;
}

namespace tether::sandbox {

struct SimulationOptions {
  std::optional<long> steps;
  std::optional<double> time;
  std::optional<double> dt;
  std::optional<std::string> solver;
  std::optional<int> iterations;
  std::optional<int> substeps;
  std::optional<double> beta;
  std::optional<std::string> warmStart;  // "on" or "off"
  std::optional<std::string> stabilisation;
  std::optional<int> positionIterations;
  std::optional<std::string> accumulate;  // "on" or "off"
  std::optional<std::string> order;
  std::optional<unsigned> seed;
  std::optional<double> relaxation;
  std::optional<double> hertz;
  std::optional<double> dampingRatio;
  std::optional<double> compliance;
};

// --dt, --solver, --iterations, --substeps, --beta, --warm-start; with withDuration also
// --steps and --time.
void addSimulationOptions(CLI::App& command, SimulationOptions& options, bool withDuration);

// The scene's settings with the command line's overrides, checked. Throws CommandError.
template <int D>
WorldSettings<D> overriddenSettings(const WorldSettings<D>& sceneSettings, const SimulationOptions& options);

// The number of steps to simulate: --steps, else --time (or the scene's duration, else
// 10 s) in whole steps of dt. Throws CommandError.
long stepsToRun(const SimulationOptions& options, const SceneInfo& info, double dt);

// Loads SCENE (a path or a built-in name) with the command line's settings applied.
// Throws CommandError.
Scene loadSceneWithOptions(const std::string& scene, const SimulationOptions& options);

// The two halves of loadSceneWithOptions, for a caller that keeps a SceneError's file
// and field (the Python module). Throws CommandError when SCENE names no readable file
// and SceneError for what is wrong inside it.
Scene loadSceneFile(const std::string& scene);
// The options applied to the scene's settings. Throws CommandError.
void applySimulationOptions(Scene& scene, const SimulationOptions& options);

}  // namespace tether::sandbox

namespace tether::sandbox {

// One step, and a CommandError (exit status 3) if it left a body's state non-finite.
template <int D>
void stepChecked(World<D>& world);

}  // namespace tether::sandbox
