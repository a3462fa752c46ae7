#pragma once
// `sandbox snapshot SCENE --out F.png [--time T | --step N [--iteration K]] [--size WxH]
// [--overlay [solver]] [--compare a,b]`: simulate to a moment (between steps, or inside
// step N after its K-th solver iteration) and render that frame off-screen, with the
// solver panel if asked; or the scene under two to four solvers in tiles (SolverTiles).

#include <optional>
#include <string>
#include <vector>

#include "sandbox/drawing/FrameOptions.h"
#include "sandbox/panels/SolverLab.h"
#include "sandbox/render/Image.h"
#include "sandbox/commands/SimulationOptions.h"

namespace tether::sandbox {

// A snapshot, as the command line asked for it, every option checked (CommandLine.cpp).
struct SnapshotPlan {
  std::string scene;
  std::string out;  // a .png file
  std::optional<double> time;
  std::optional<long> step;
  std::optional<int> iteration;  // with step N >= 1: stop inside step N after this iteration
  SimulationOptions simulation;
  FrameSettings look;
  std::vector<std::string> compare;  // 2 to 4 solvers: a tiled frame of the scene under each
  bool allowLongRun = false;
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
Snapshot takeSnapshot(const SnapshotPlan& plan);

// The frame of a world as it is now, between steps or inside one, framed like every
// picture of its scene: on the whole run of SCENE under these options (pictureOfRun
// over framingSteps). With settings.solverPanel, the solver panel is drawn from lab,
// attached to the world before the step shown began. Throws CommandError.
template <int D>
Snapshot renderWorld(const World<D>& world, const SolverLab& lab, const FrameSettings& settings,
                     const std::string& scene, const SimulationOptions& simulation, const SceneInfo& info);

int snapshotCommand(const SnapshotPlan& plan);

}  // namespace tether::sandbox
