#include "sandbox/render/FrameLayout.h"

#include <cmath>

#include "sandbox/render/ImGuiLayer.h"

namespace tether::render {

namespace {

// Wide enough for a swatch, the longest kind's name ("prismatic") and a gap,
// in units of the font size.
constexpr float legendEntryEms = 8.0f;

}  // namespace

TextNeeds textNeedsOf(const DrawList& list) {
  TextNeeds needs;
  needs.overlayLines = int(list.overlayLines.size());
  if (list.legend.visible) {
    if (list.legend.entries.empty()) needs.colourBar = true;
    else needs.legendEntries = int(list.legend.entries.size());
  }
  return needs;
}

FrameLayout layoutFrame(int width, int height, const TextNeeds& needs) {
  FrameLayout layout;
  layout.width = width;
  layout.height = height;
  layout.fontPixels = ImGuiLayer::fontPixelsFor(height);
  layout.lineHeight = std::round(1.3f * layout.fontPixels);
  layout.padding = std::round(0.5f * layout.fontPixels);
  const float w = float(width), h = float(height);

  float top = 0.0f, bottom = h;
  if (needs.overlayLines > 0) {
    top = std::min(h, 2.0f * layout.padding + float(needs.overlayLines) * layout.lineHeight);
    layout.overlay = {0.0f, 0.0f, w, top};
  }
  int legendRows = 0;
  if (needs.legendEntries > 0) {
    layout.legendEntryWidth = std::round(legendEntryEms * layout.fontPixels);
    layout.legendColumns = std::max(1, int((w - 2.0f * layout.padding) / layout.legendEntryWidth));
    legendRows = (needs.legendEntries + layout.legendColumns - 1) / layout.legendColumns;
  } else if (needs.colourBar) {
    legendRows = 1;
  }
  if (legendRows > 0) {
    bottom = std::max(top, h - (2.0f * layout.padding + float(legendRows) * layout.lineHeight));
    layout.legend = {0.0f, bottom, w, h};
  }
  layout.scene = {0.0f, top, w, bottom};
  // A frame too small for its text (a thumbnail with an overlay): the scene keeps the
  // whole frame and the text goes over it, rather than the scene shrinking to nothing.
  if (layout.scene.height() < h / 3.0f) layout.scene = {0.0f, 0.0f, w, h};
  return layout;
}

}  // namespace tether::render
