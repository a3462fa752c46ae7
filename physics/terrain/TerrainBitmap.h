#pragma once
// The ground of a 2D level as a grid of square cells, each solid or air: the decoded
// level image (one cell per pixel, an opaque pixel is solid), placed in the world.
// Physics reads no files: the sandbox decodes the PNG and hands this over.
//
// Cell (i, j) covers [i, i + 1] x [j, j + 1] in cell units, that is the world square
//   [origin.x + i s, origin.x + (i + 1) s] x [origin.y + j s, origin.y + (j + 1) s],
// s = cellSize; row j = 0 is the bottom of the level (an image's last row).

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tether {

struct TerrainBitmap {
  int width = 0;
  int height = 0;
  double cellSize = 1.0;                         // metres per cell
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // world position of the bottom-left corner
  std::vector<std::uint8_t> solid;               // width * height, row by row from the bottom: 1 solid

  bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < width && j < height; }
  // Outside the bitmap is air.
  bool isSolid(int i, int j) const { return inside(i, j) && solid[size_t(j) * size_t(width) + size_t(i)] != 0; }
  void setSolid(int i, int j, bool value) { solid[size_t(j) * size_t(width) + size_t(i)] = value ? 1 : 0; }

  Eigen::Vector2d cellCentre(int i, int j) const {
    return origin + cellSize * Eigen::Vector2d(double(i) + 0.5, double(j) + 0.5);
  }
  // The cell a world point falls in; a point outside the bitmap gives a cell one step
  // outside it (column -1 or width, row -1 or height).
  Eigen::Vector2i cellAt(const Eigen::Vector2d& point) const {
    const Eigen::Vector2d local = (point - origin) / cellSize;
    const double i = std::clamp(std::floor(local.x()), -1.0, double(width));
    const double j = std::clamp(std::floor(local.y()), -1.0, double(height));
    return Eigen::Vector2i(int(i), int(j));
  }
  long solidCount() const {
    long count = 0;
    for (std::uint8_t cell : solid) count += cell != 0;
    return count;
  }
};

}  // namespace tether
