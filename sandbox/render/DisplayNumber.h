#pragma once
// A number as text for a picture: three significant digits (%.3g), for labels, the
// overlay and the legend.

#include <cstdio>
#include <string>

namespace tether::render {

inline std::string displayNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

}  // namespace tether::render
