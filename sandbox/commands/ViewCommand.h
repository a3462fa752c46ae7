#pragma once
// `sandbox view SCENE`: the scene in a window (GLFW) with the control panel. Without a
// display it says so, points to `snapshot` and `run --frames`, and exits with status 1.
// --screenshot F.png --exit-after N captures the window after N frames and quits (tests).

#include <string>

#include "sandbox/drawing/FrameOptions.h"
#include "sandbox/commands/SimulationOptions.h"

namespace tether::sandbox {

// A window, as the command line asked for it, every option checked (CommandLine.cpp).
struct ViewPlan {
  std::string scene;
  std::string screenshot;  // "": none (needs exitAfter > 0)
  long exitAfter = 0;      // frames; 0 runs until the window is closed
  bool paused = false;
  bool hideUi = false;
  SimulationOptions simulation;
  FrameSettings look;
};

int viewCommand(const ViewPlan& plan);

}  // namespace tether::sandbox
