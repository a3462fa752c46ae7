#pragma once
// Terrain bitmaps drawn as text for the tests: one string per row, top row first (as the
// level image would show it), '#' solid and anything else air.

#include <string>
#include <vector>

#include "physics/terrain/TerrainBitmap.h"

namespace tether::testing {

inline TerrainBitmap bitmapFromPicture(const std::vector<std::string>& rowsFromTop, double cellSize = 1.0,
                                       const Eigen::Vector2d& origin = Eigen::Vector2d::Zero()) {
  TerrainBitmap bitmap;
  bitmap.height = int(rowsFromTop.size());
  bitmap.width = bitmap.height > 0 ? int(rowsFromTop[0].size()) : 0;
  bitmap.cellSize = cellSize;
  bitmap.origin = origin;
  bitmap.solid.assign(size_t(bitmap.width) * size_t(bitmap.height), 0);
  for (int row = 0; row < bitmap.height; ++row) {
    for (int i = 0; i < bitmap.width && i < int(rowsFromTop[size_t(row)].size()); ++i) {
      bitmap.setSolid(i, bitmap.height - 1 - row, rowsFromTop[size_t(row)][size_t(i)] == '#');
    }
  }
  return bitmap;
}

// A bitmap of the given size, solid where inside(i, j) says (j counted from the bottom).
template <class Inside>
TerrainBitmap bitmapWhere(int width, int height, double cellSize, const Eigen::Vector2d& origin, Inside inside) {
  TerrainBitmap bitmap;
  bitmap.width = width;
  bitmap.height = height;
  bitmap.cellSize = cellSize;
  bitmap.origin = origin;
  bitmap.solid.assign(size_t(width) * size_t(height), 0);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) bitmap.setSolid(i, j, inside(i, j));
  }
  return bitmap;
}

}  // namespace tether::testing
