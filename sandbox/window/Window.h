#pragma once
// A GLFW window with an OpenGL 3.3 core context, GL functions loaded for it (glad), and
// Dear ImGui's GLFW platform backend on top of the ImGuiLayer. The only file that
// includes GLFW.

#include <memory>
#include <string>

#include "sandbox/render/ImGuiLayer.h"

struct GLFWwindow;

namespace tether::window {

// What the user did with the mouse and keys this frame, outside the ImGui panels.
struct WindowInput {
  float mouseX = 0.0f, mouseY = 0.0f;  // the cursor, window pixels from the top left
  bool leftPressed = false;          // the left button went down this frame (outside the panels)
  bool leftReleased = false;
  bool leftDown = false;
  float dragX = 0.0f, dragY = 0.0f;  // left button drag, pixels
  float panX = 0.0f, panY = 0.0f;    // right or middle button drag, pixels
  float scroll = 0.0f;               // wheel notches, positive away from the user
  bool togglePlay = false;           // space
  bool stepOnce = false;             // right arrow or S
  bool stepBack = false;             // backspace or B: one step back in the history
  bool restart = false;              // R
  bool toggleRecording = false;      // V: record the window to a video (or frames) and stop
  bool reload = false;               // L: load the scene file again (also when it changes)
  // Game keys (the ninja rope): held keys as -1, 0 or 1, and presses.
  float swing = 0.0f;                // A left, D right
  float reel = 0.0f;                 // W in (-1), Q out (+1)
  float aim = 0.0f;                  // up arrow raises the aim, down arrow lowers it
  bool fire = false;                 // F: fire, or let go when hooked
  bool explode = false;              // E: blow a crater where the aim meets the ground
};

class Window {
 public:
  // Throws render::RenderError when there is no display or no OpenGL 3.3. uiScale
  // multiplies the panels' font and sizes (a projector); the display's own content
  // scale (a high-DPI screen) comes on top.
  Window(const std::string& title, int width, int height, float uiScale = 1.0f);
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;
  ~Window();

  bool shouldClose() const;
  // Polls events and starts the ImGui frame; returns this frame's input.
  WindowInput beginFrame();
  void framebufferSize(int& width, int& height) const;
  void drawUi();   // this frame's ImGui into the bound framebuffer
  void present();  // swap buffers
  // The panels' font size in pixels (with the UI scale): it sets their layout.
  float fontPixels() const { return fontPixels_; }
  // Seconds since the last frame began (wall time).
  double frameSeconds() const { return frameSeconds_; }

 private:
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<render::ImGuiLayer> imgui_;
  double lastX_ = 0.0, lastY_ = 0.0;
  bool leftWasDown_ = false;
  float fontPixels_ = 13.0f;
  double lastFrameTime_ = 0.0, frameSeconds_ = 0.0;
};

// Whether a display is there to open a window on (X11 or Wayland).
bool displayAvailable();

}  // namespace tether::window
