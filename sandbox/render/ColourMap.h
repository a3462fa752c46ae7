#pragma once
// A perceptually ordered colour map (the five anchor colours of matplotlib's viridis,
// interpolated linearly): dark blue for small values, yellow for large. Used for
// colouring constraints by error or |lambda| and for the legend that explains it.

#include <algorithm>
#include <array>

#include "sandbox/render/DrawList.h"

namespace tether::render {

inline Colour colourMap(float t) {
  static constexpr std::array<std::array<float, 3>, 5> anchors = {{
      {0.267f, 0.005f, 0.329f},
      {0.230f, 0.322f, 0.546f},
      {0.128f, 0.567f, 0.551f},
      {0.369f, 0.789f, 0.383f},
      {0.993f, 0.906f, 0.144f},
  }};
  t = std::clamp(t, 0.0f, 1.0f) * float(anchors.size() - 1);
  const int i = std::min(int(t), int(anchors.size()) - 2);
  const float f = t - float(i);
  Colour c;
  c.r = anchors[i][0] + f * (anchors[i + 1][0] - anchors[i][0]);
  c.g = anchors[i][1] + f * (anchors[i + 1][1] - anchors[i][1]);
  c.b = anchors[i][2] + f * (anchors[i + 1][2] - anchors[i][2]);
  return c;
}

}  // namespace tether::render
