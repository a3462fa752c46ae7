#pragma once
// How frames look, for every command that renders (snapshot, run --frames/--video,
// view): size, overlay text, what colours the constraints, which labels are drawn.

#include <string>

#include "sandbox/CommandError.h"
#include "sandbox/SceneDrawing.h"

namespace CLI {
class App;
}

namespace tether::sandbox {

struct FrameOptions {
  std::string size;                // "WxH"; empty: the command's default
  std::string overlay;             // "" none, "text" (--overlay), "solver" (text and the solver panel)
  std::string highlight;           // a constraint name: drawn highlighted, with its force
  std::string colourBy = "error";  // type | error | lambda
  std::string labels = "none";     // none | bodies | constraints | all
};

void addFrameOptions(CLI::App& command, FrameOptions& options, bool withSize = true);

struct FrameSettings {
  int width = 1280;
  int height = 720;
  DrawOptions draw;
  bool solverPanel = false;
};

// Checks the options. Throws CommandError naming the option and what was expected.
FrameSettings frameSettings(const FrameOptions& options, const std::string& sceneName, int defaultWidth,
                            int defaultHeight);

// The index of the --highlight constraint in the world (-1 when none is asked for).
// Throws CommandError for a name the scene does not have.
template <int D>
int highlightedConstraint(const FrameOptions& options, const World<D>& world) {
  if (options.highlight.empty()) return -1;
  for (size_t i = 0; i < world.constraints().size(); ++i) {
    if (world.constraints()[i]->name() == options.highlight) return int(i);
  }
  throw CommandError("--highlight: the scene has no constraint named '" + options.highlight + "'");
}

}  // namespace tether::sandbox
