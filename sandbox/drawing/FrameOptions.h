#pragma once
// How frames look, for every command that renders (snapshot, run --frames/--video,
// view): size, overlay text, what colours the constraints, which labels are drawn, and
// the constraint to highlight. Read and checked from the command line once
// (CommandLine.cpp).

#include <optional>
#include <string>

#include "sandbox/commands/CommandError.h"
#include "sandbox/drawing/SceneDrawing.h"

namespace tether::sandbox {

// How frames should look, in the words a user gives (the command line, Python's keywords).
struct FrameLook {
  std::string size;                    // "WxH"; empty: the command's default
  std::optional<std::string> overlay;  // absent: none; "" or "text": the text; "solver": and the solver panel
  std::string highlight;               // a constraint's name
  std::string colourBy = "error";      // type | error | lambda
  std::string labels = "none";         // none | bodies | constraints | all
};

struct FrameSettings {
  int width = 1280;
  int height = 720;
  DrawOptions draw;
  bool solverPanel = false;
  std::string highlight;  // a constraint's name (draw.highlightConstraint is its index, once the scene is known)
};

// The look checked into settings. Throws CommandError (usage) naming the option.
FrameSettings checkedFrameSettings(const FrameLook& look, int defaultWidth, int defaultHeight);

// The index of the highlighted constraint in the world (-1 when none is asked for).
// Throws CommandError for a name the scene does not have.
template <int D>
int highlightedConstraint(const FrameSettings& settings, const World<D>& world) {
  if (settings.highlight.empty()) return -1;
  for (size_t i = 0; i < world.constraints().size(); ++i) {
    if (world.constraints()[i]->name() == settings.highlight) return int(i);
  }
  throw CommandError("--highlight: the scene has no constraint named '" + settings.highlight + "'", exitUsage);
}

}  // namespace tether::sandbox
