#include "physics/terrain/MarchingSquares.h"

#include <array>

namespace tether {

namespace {

// Crossing points live on side midpoints, which are whole numbers in half-cell units:
// the side between samples (i, j) and (i + 1, j) has its midpoint at (2i + 2, 2j + 1),
// the side between (i, j) and (i, j + 1) at (2i + 1, 2j + 2). All lie in
// [0, 2 width] x [0, 2 height].
struct HalfCellGrid {
  int columns, rows;  // 2 width + 1, 2 height + 1
  int index(int x, int y) const { return y * columns + x; }
};

}  // namespace

std::vector<std::vector<Eigen::Vector2d>> traceOutlines(const TerrainBitmap& bitmap) {
  const HalfCellGrid grid{2 * bitmap.width + 1, 2 * bitmap.height + 1};
  // next[p]: the end of the outline segment that starts at point p, or -1.
  std::vector<int> next(size_t(grid.columns) * size_t(grid.rows), -1);

  // Every square between samples (i, j) .. (i + 1, j + 1), the ring of squares half
  // outside the bitmap included.
  for (int j = -1; j < bitmap.height; ++j) {
    for (int i = -1; i < bitmap.width; ++i) {
      // Corners counter-clockwise from the bottom left, and side k from corner k to k + 1.
      const std::array<bool, 4> solid = {bitmap.isSolid(i, j), bitmap.isSolid(i + 1, j), bitmap.isSolid(i + 1, j + 1),
                                         bitmap.isSolid(i, j + 1)};
      const std::array<int, 4> midpoint = {grid.index(2 * i + 2, 2 * j + 1), grid.index(2 * i + 3, 2 * j + 2),
                                           grid.index(2 * i + 2, 2 * j + 3), grid.index(2 * i + 1, 2 * j + 2)};
      std::array<int, 4> crossingSide{};
      int crossings = 0;
      for (int k = 0; k < 4; ++k) {
        if (solid[size_t(k)] != solid[size_t((k + 1) % 4)]) crossingSide[size_t(crossings++)] = k;
      }
      for (int c = 0; c < crossings; ++c) {
        const int side = crossingSide[size_t(c)];
        if (!solid[size_t(side)]) continue;  // an "in": segments start at an "out"
        const int joined = crossingSide[size_t((c + 1) % crossings)];
        next[size_t(midpoint[size_t(side)])] = midpoint[size_t(joined)];
      }
    }
  }

  std::vector<std::vector<Eigen::Vector2d>> loops;
  std::vector<Eigen::Vector2i> raw;
  for (int start = 0; start < int(next.size()); ++start) {
    if (next[size_t(start)] < 0) continue;
    raw.clear();
    for (int p = start; next[size_t(p)] >= 0;) {
      raw.emplace_back(p % grid.columns, p / grid.columns);
      const int following = next[size_t(p)];
      next[size_t(p)] = -1;  // walked
      p = following;
    }
    // Merge collinear vertices (exact: the coordinates are integers). Start from a
    // corner, so the first vertex kept is one.
    const size_t n = raw.size();
    auto turns = [&](size_t k) {
      const Eigen::Vector2i in = raw[k] - raw[(k + n - 1) % n], out = raw[(k + 1) % n] - raw[k];
      return in.x() * out.y() - in.y() * out.x() != 0;
    };
    size_t first = 0;
    while (first < n && !turns(first)) ++first;
    std::vector<Eigen::Vector2d> loop;
    for (size_t step = 0; step < n; ++step) {
      const size_t k = (first + step) % n;
      if (turns(k)) loop.emplace_back(0.5 * double(raw[k].x()), 0.5 * double(raw[k].y()));
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace tether
