#pragma once
// Key and mouse events replayed at given frames (`sandbox view --input FILE.json`), so the
// window's interaction can be tested under Xvfb and a demo recorded the same way twice.
//
//   { "events": [
//       { "frame": 10, "key": "space" },                 a press: space, s, r, f, e, v, l, right, b
//       { "frame": 20, "hold": "d", "frames": 30 },      held for a number of frames: a, d, w, q, up, down
//       { "frame": 50, "mouse": "press", "at": [640, 300] },   the left button, window pixels
//       { "frame": 51, "mouse": "move", "at": [700, 300] },
//       { "frame": 80, "mouse": "release" },
//       { "frame": 90, "scroll": 2 } ] }
//
// Frames count from 1 (the first frame the window shows). The events join what the real
// keyboard and mouse do.

#include <string>
#include <vector>

#include "sandbox/window/Window.h"

namespace tether::window {

class ScriptedInput {
 public:
  ScriptedInput() = default;
  // Throws sandbox::CommandError naming the file and the field for anything wrong in it.
  static ScriptedInput fromFile(const std::string& path);

  // Adds this frame's events to input.
  void apply(long frame, WindowInput& input);
  bool empty() const { return events_.empty(); }
  long lastFrame() const;

 private:
  struct Event {
    long frame = 0;
    enum class Kind { Key, Hold, MousePress, MouseMove, MouseRelease, Scroll } kind = Kind::Key;
    std::string name;  // key
    long frames = 1;   // hold
    float x = 0.0f, y = 0.0f;
    float scroll = 0.0f;
  };
  std::vector<Event> events_;
  bool mouseDown_ = false;
  float mouseX_ = 0.0f, mouseY_ = 0.0f;
};

}  // namespace tether::window
