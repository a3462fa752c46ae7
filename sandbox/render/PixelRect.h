#pragma once
// A rectangle of a frame in pixels, origin top left, y down: where the scene, the
// overlay text and the legend go (FrameLayout), and a tile of a tiled frame.

#include <algorithm>

namespace tether::render {

struct PixelRect {
  float left = 0.0f, top = 0.0f, right = 0.0f, bottom = 0.0f;

  float width() const { return right - left; }
  float height() const { return bottom - top; }
  bool empty() const { return right <= left || bottom <= top; }
  // Whether the two share any area (touching edges do not count).
  bool intersects(const PixelRect& other) const {
    return !empty() && !other.empty() && left < other.right && other.left < right && top < other.bottom &&
           other.top < bottom;
  }
  // Whether the pixel at (x, y) is inside (the left and top edges are, the right and bottom are not).
  bool contains(float x, float y) const { return x >= left && x < right && y >= top && y < bottom; }
  bool contains(const PixelRect& other) const {
    return other.left >= left && other.right <= right && other.top >= top && other.bottom <= bottom;
  }
};

}  // namespace tether::render
