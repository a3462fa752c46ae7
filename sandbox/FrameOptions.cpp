#include "sandbox/FrameOptions.h"

#include <CLI/CLI.hpp>

#include <charconv>

#include "sandbox/CommandError.h"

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
  return e1 == std::errc() && e2 == std::errc() && afterWidth == begin + x && afterHeight == end &&
         width >= 16 && height >= 16 && width <= maxFrameSide && height <= maxFrameSide;
}

}  // namespace

void addFrameOptions(CLI::App& command, FrameOptions& o, bool withSize) {
  if (withSize) command.add_option("--size", o.size, "Frame size WxH (default 1280x720)");
  command.add_option("--overlay", o.overlay, "Overlay scene name, time, solver settings and max |C|; "
                     "`--overlay solver` adds the solver panel")
      ->expected(0, 1)
      ->default_str("text");
  command.add_option("--highlight", o.highlight, "Highlight this constraint and draw its force");
  command.add_option("--colour-by,--color-by", o.colourBy, "Colour constraints by: type, error or lambda");
  command.add_option("--labels", o.labels, "Draw names and values: none, bodies, constraints or all");
}

FrameSettings frameSettings(const FrameOptions& o, const std::string& sceneName, int defaultWidth, int defaultHeight) {
  FrameSettings s;
  s.width = defaultWidth;
  s.height = defaultHeight;
  if (!o.size.empty() && !parseSize(o.size, s.width, s.height)) {
    throw CommandError("--size: expected WIDTHxHEIGHT in pixels, each from 16 to " + std::to_string(maxFrameSide) +
                       " (for example 1280x720), got '" + o.size + "'");
  }
  if (!parseColourBy(o.colourBy, s.draw.colourBy)) {
    throw CommandError("--colour-by: expected type, error or lambda, got '" + o.colourBy + "'");
  }
  if (o.labels == "bodies" || o.labels == "all") s.draw.bodyLabels = true;
  if (o.labels == "constraints" || o.labels == "all") s.draw.constraintLabels = true;
  if (o.labels != "none" && o.labels != "bodies" && o.labels != "constraints" && o.labels != "all") {
    throw CommandError("--labels: expected none, bodies, constraints or all, got '" + o.labels + "'");
  }
  if (!o.overlay.empty() && o.overlay != "text" && o.overlay != "solver") {
    throw CommandError("--overlay: expected nothing, 'text' or 'solver', got '" + o.overlay +
                       "' (a scene name goes before the options)");
  }
  s.draw.overlay = !o.overlay.empty();
  s.solverPanel = o.overlay == "solver";
  s.draw.sceneName = sceneName;
  return s;
}

}  // namespace tether::sandbox
