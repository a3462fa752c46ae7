#include "sandbox/drawing/FrameOptions.h"

#include <charconv>

namespace tether::sandbox {

namespace {

constexpr int maxFrameSide = 4096;  // 4x multisampled, a 4096x4096 frame takes 512 MB


// "1280x720" -> 1280, 720; false unless both are whole numbers from 16 to maxFrameSide.
bool parseSize(const std::string& text, int& width, int& height) {
  const size_t x = text.find('x');
  if (x == std::string::npos) return false;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  auto [afterWidth, e1] = std::from_chars(begin, begin + x, width);
  auto [afterHeight, e2] = std::from_chars(begin + x + 1, end, height);
  return e1 == std::errc() && e2 == std::errc() && afterWidth == begin + x && afterHeight == end && width >= 16 &&
         height >= 16 && width <= maxFrameSide && height <= maxFrameSide;
}

}  // namespace

FrameSettings checkedFrameSettings(const FrameLook& look, int defaultWidth, int defaultHeight) {
  FrameSettings s;
  s.width = defaultWidth;
  s.height = defaultHeight;
  if (!look.size.empty() && !parseSize(look.size, s.width, s.height)) {
    usage("--size: expected WIDTHxHEIGHT in pixels, each from 16 to " + std::to_string(maxFrameSide) +
          " (for example 1280x720), got '" + look.size + "'");
  }
  if (!parseColourBy(look.colourBy, s.draw.colourBy)) {
    usage("--colour-by: expected type, error or lambda, got '" + look.colourBy + "'");
  }
  if (look.labels != "none" && look.labels != "bodies" && look.labels != "constraints" && look.labels != "all") {
    usage("--labels: expected none, bodies, constraints or all, got '" + look.labels + "'");
  }
  s.draw.bodyLabels = look.labels == "bodies" || look.labels == "all";
  s.draw.constraintLabels = look.labels == "constraints" || look.labels == "all";
  if (look.overlay && !look.overlay->empty() && *look.overlay != "text" && *look.overlay != "solver") {
    usage("--overlay: expected nothing, 'text' or 'solver', got '" + *look.overlay +
          "' (a scene name goes before the options)");
  }
  s.draw.overlay = look.overlay.has_value();
  s.solverPanel = look.overlay && *look.overlay == "solver";
  s.highlight = look.highlight;
  return s;
}

}  // namespace tether::sandbox
