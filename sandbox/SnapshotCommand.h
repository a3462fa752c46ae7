#pragma once
// `sandbox snapshot SCENE --out F.png [--time T | --step N [--iteration K]] [--size WxH]
// [--overlay [solver]]`: simulate to a moment (between steps, or inside step N after its
// K-th solver iteration) and render that frame off-screen, with the solver panel if asked.

#include <optional>
#include <string>

#include "sandbox/FrameOptions.h"
#include "sandbox/SolverLab.h"
#include "sandbox/render/Image.h"
#include "sandbox/SimulationOptions.h"

namespace tether::sandbox {

struct SnapshotOptions {
  std::string scene;
  std::string out;
  std::optional<double> time;
  std::optional<long> step;
  std::optional<int> iteration;  // with --step N: stop after this iteration of step N
  SimulationOptions simulation;
  FrameOptions frame;
};

struct Snapshot {
  render::Image image;
  std::string sceneName;
  double time = 0.0;
  long step = 0;       // whole steps done
  int iteration = 0;   // > 0: stopped inside step `step + 1` after this iteration
  std::string renderer;  // the OpenGL renderer and version that drew it
};

// Simulates to the moment and renders it. Throws CommandError.
Snapshot takeSnapshot(const SnapshotOptions& options);

// The frame of a world as it is now, between steps or inside one, framed like every
// picture of its scene: on the whole run of SCENE under these options (boundsOverRun
// over framingSteps). With settings.solverPanel, the solver panel is drawn from lab,
// attached to the world before the step shown began. Throws CommandError.
template <int D>
Snapshot renderWorld(const World<D>& world, const SolverLab& lab, const FrameSettings& settings,
                     const std::string& scene, const SimulationOptions& simulation, const SceneInfo& info);

void addSnapshotCommand(CLI::App& app, SnapshotOptions& options);
int snapshotCommand(const SnapshotOptions& options);

}  // namespace tether::sandbox
