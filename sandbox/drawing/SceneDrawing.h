#pragma once
// The draw list of a world: a pure function from bodies and constraints to the
// renderer's primitives. Bodies are drawn as their shapes; rods and ropes as tubes
// between their anchors (a slack rope sags by its spare length); anchors and pivots as
// small spheres. Constraints are coloured by their error |C| or by |lambda|, with a
// legend, or by their type.

#include <cstdint>
#include <string>

#include "physics/world/World.h"
#include "sandbox/render/DrawList.h"

namespace tether::sandbox {

enum class ColourBy { Type, Error, Impulse };

struct DrawOptions {
  ColourBy colourBy = ColourBy::Error;
  bool bodyLabels = false;        // body names
  bool constraintLabels = false;  // constraint names with C and lambda
  bool overlay = false;           // scene name, time, solver settings, max |C|
  std::string sceneName;          // for the overlay
  int highlightConstraint = -1;   // drawn in magenta with its force on body b as an arrow
  // Fixed over a run, so that colours compare across its frames (from the framing pass,
  // drawing/FrameView.h): the top of the |C| and |lambda| scales (0: this frame's own
  // largest value), and the kinds the type legend lists (a KindSet; 0: those in this frame).
  double errorScale = 0.0;
  double impulseScale = 0.0;
  std::uint32_t legendKinds = 0;
};

template <int D>
render::DrawList buildDrawList(const World<D>& world, const DrawOptions& options);

// The largest value constraints are coloured by (|C| or |lambda|; 0 for Type) in the
// world as it is now, the same the draw list's colour scale takes.
template <int D>
double largestColourValue(const World<D>& world, ColourBy colourBy);

// Parses "type", "error" or "lambda"; false for anything else.
bool parseColourBy(const std::string& text, ColourBy& colourBy);

}  // namespace tether::sandbox
