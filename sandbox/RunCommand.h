#pragma once
// `sandbox run SCENE [options]`: simulate headless; write state, metrics, frames, video.

#include <string>

#include "sandbox/FrameOptions.h"
#include "sandbox/SimulationOptions.h"

namespace tether::sandbox {

struct RunOptions {
  std::string scene;
  SimulationOptions simulation;
  std::string stateOut;
  std::string metrics;
  std::string trace;   // solver trace CSV
  std::string traceSteps;        // "A:B"
  std::string traceConstraints;  // "rod1,rod2"
  std::string frames;  // folder for PNG frames
  long every = 1;      // a frame every N steps
  std::string video;   // .mp4 or .gif, through ffmpeg
  FrameOptions frame;
  std::string compare;  // "a,b,c": run under each solver, print a table
};

void addRunCommand(CLI::App& app, RunOptions& options);

// Returns the exit status; throws CommandError for bad input.
int runCommand(const RunOptions& options);

}  // namespace tether::sandbox
