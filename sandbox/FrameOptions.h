#pragma once
// How frames look, for every command that renders (snapshot, run --frames/--video,
// view): size, overlay text, what colours the constraints, which labels are drawn.

#include <string>

#include "sandbox/SceneDrawing.h"

namespace CLI {
class App;
}

namespace tether::sandbox {

struct FrameOptions {
  std::string size;                // "WxH"; empty: the command's default
  bool overlay = false;
  std::string colourBy = "error";  // type | error | lambda
  std::string labels = "none";     // none | bodies | constraints | all
};

void addFrameOptions(CLI::App& command, FrameOptions& options, bool withSize = true);

struct FrameSettings {
  int width = 1280;
  int height = 720;
  DrawOptions draw;
};

// Checks the options. Throws CommandError naming the option and what was expected.
FrameSettings frameSettings(const FrameOptions& options, const std::string& sceneName, int defaultWidth,
                            int defaultHeight);

}  // namespace tether::sandbox
