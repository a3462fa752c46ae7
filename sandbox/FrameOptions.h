#pragma once
// How frames look, for every command that renders (snapshot, run --frames/--video,
// view): size, overlay text, what colours the constraints, which labels are drawn, and
// the constraint to highlight. Read and checked from the command line once
// (CommandLine.cpp).

#include <string>

#include "sandbox/CommandError.h"
#include "sandbox/SceneDrawing.h"

namespace tether::sandbox {

struct FrameSettings {
  int width = 1280;
  int height = 720;
  DrawOptions draw;
  bool solverPanel = false;
  std::string highlight;  // a constraint's name (draw.highlightConstraint is its index, once the scene is known)
};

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
