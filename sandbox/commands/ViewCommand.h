#pragma once
// `sandbox view SCENE`: the scene in a window (GLFW) with the control panel. Without a
// display it says so, points to `snapshot` and `run --frames`, and exits with status 1.
// --screenshot F.png --exit-after N captures the window after N frames and quits (tests).

#include <string>
#include <vector>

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
  std::vector<std::string> compare;  // 2 to 4 solvers: the scene under each, in tiles stepped together
  float uiScale = 1.0f;              // the panels' size, for projectors (times the display's own scale)
  std::string input;                 // key and mouse events to replay (ScriptedInput.h)
  std::string recordTo;              // where V records the window (default tether_recording_N.mp4)
};

int viewCommand(const ViewPlan& plan);

}  // namespace tether::sandbox
