#pragma once
// `sandbox snapshot SCENE --out F.png [--time T | --step N] [--size WxH] [--overlay]`:
// simulate to a moment and render that frame off-screen.

#include <optional>
#include <string>

#include "sandbox/FrameOptions.h"
#include "sandbox/render/Image.h"
#include "sandbox/SimulationOptions.h"

namespace tether::sandbox {

struct SnapshotOptions {
  std::string scene;
  std::string out;
  std::optional<double> time;
  std::optional<long> step;
  SimulationOptions simulation;
  FrameOptions frame;
};

struct Snapshot {
  render::Image image;
  std::string sceneName;
  double time = 0.0;
  long step = 0;
  std::string renderer;  // the OpenGL renderer and version that drew it
};

// Simulates to the moment and renders it. Throws CommandError.
Snapshot takeSnapshot(const SnapshotOptions& options);

void addSnapshotCommand(CLI::App& app, SnapshotOptions& options);
int snapshotCommand(const SnapshotOptions& options);

}  // namespace tether::sandbox
