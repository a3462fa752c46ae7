#pragma once
// `sandbox run SCENE [options]`: simulate headless; write state, metrics, trace, frames,
// video, all together at the end (or none of them), or compare solvers: in a table, or
// with --frames/--video side by side in tiled frames (SolverTiles).

#include <optional>
#include <string>
#include <vector>

#include "sandbox/drawing/FrameOptions.h"
#include "sandbox/output/FrameRecorder.h"
#include "sandbox/commands/SimulationOptions.h"
#include "sandbox/output/TraceWriter.h"

namespace tether::sandbox {

struct TracePlan {
  std::string path;
  TraceFilter filter;
};

// A run, as the command line asked for it, every option checked (CommandLine.cpp).
struct RunPlan {
  std::string scene;
  SimulationOptions simulation;
  std::string stateOut;  // "": none
  std::string metrics;
  std::optional<TracePlan> trace;
  FrameOutputs frames;  // PNG folder and/or video; both empty: no frames
  FrameSettings look;   // how the frames look
  std::vector<std::string> compare;  // solvers to compare: a table, or with frames (2 to 4) tiled frames
  std::string resume;   // a state file to continue from
  bool allowLongRun = false;
};

// Returns the exit status; throws CommandError for bad input.
int runCommand(const RunPlan& plan);

}  // namespace tether::sandbox
