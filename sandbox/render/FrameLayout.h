#pragma once
// Where the text of a frame goes, so that it never covers the scene: the overlay lines
// (scene name, time, solver, max |C|) in a strip along the top, the legend in a strip
// along the bottom, and the scene framed in what is left between them. Text is sized
// to the frame (ImGuiLayer::fontPixelsFor: 13 px at 640x360, 27 px at 1920x1080).
//
// Pure arithmetic on the frame's size and what the text needs (no font is measured),
// so the camera can be framed clear of the strips before anything is drawn, and the
// text layer draws into exactly the rectangles the camera was framed around.

#include "sandbox/render/DrawList.h"
#include "sandbox/render/PixelRect.h"

namespace tether::render {

// What a frame's text needs room for.
struct TextNeeds {
  int overlayLines = 0;   // 0: no overlay strip
  bool colourBar = false;  // a legend of a colour scale (one line)
  int legendEntries = 0;   // a legend of named colours (as many rows as they need)
};

TextNeeds textNeedsOf(const DrawList& list);

struct FrameLayout {
  int width = 0, height = 0;
  float fontPixels = 13.0f;  // the text's size
  float lineHeight = 17.0f;  // from one line of text to the next
  float padding = 6.0f;      // between a strip's edge and its text
  PixelRect overlay;         // the top strip; empty without an overlay
  PixelRect legend;          // the bottom strip; empty without a legend
  PixelRect scene;           // the rest: the camera frames the scene here
  // A legend of named colours: entries in a grid of this many columns, each this wide.
  int legendColumns = 1;
  float legendEntryWidth = 0.0f;
};

FrameLayout layoutFrame(int width, int height, const TextNeeds& needs);

}  // namespace tether::render
