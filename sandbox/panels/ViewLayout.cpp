#include "sandbox/panels/ViewLayout.h"

#include <algorithm>

namespace tether::sandbox {

ViewLayout layoutView(int width, int height, float fontPixels, bool dockOpen, bool hidden) {
  const float w = float(width), h = float(height);
  ViewLayout layout;
  if (hidden) {
    layout.scene = {0.0f, 0.0f, w, h};  // left, top, right, bottom
    return layout;
  }
  // The side bar holds about 26 characters a line; never more than 40 % of the width.
  const float sideWidth = std::min(26.0f * fontPixels, 0.4f * w);
  // The dock: a title bar when folded; unfolded, the solver panel's table and plots
  // (a third of the height, at least 12 lines and at most half the window).
  const float titleBar = 1.6f * fontPixels + 4.0f;
  const float dockHeight = dockOpen ? std::clamp(0.34f * h, std::min(12.0f * fontPixels, 0.5f * h), 0.5f * h) : titleBar;
  layout.sideBar = {w - sideWidth, 0.0f, w, h};
  layout.bottomDock = {0.0f, h - dockHeight, w - sideWidth, h};
  layout.scene = {0.0f, 0.0f, w - sideWidth, h - dockHeight};
  return layout;
}

}  // namespace tether::sandbox
