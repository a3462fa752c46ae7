#pragma once
// `sandbox snapshot SCENE --out F.png [--time T | --step N] [--size WxH] [--overlay]`:
// simulate to a moment and render that frame off-screen.

#include <optional>
#include <string>

#include "sandbox/FrameOptions.h"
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

void addSnapshotCommand(CLI::App& app, SnapshotOptions& options);
int snapshotCommand(const SnapshotOptions& options);

}  // namespace tether::sandbox
