#pragma once
// Dear ImGui on the current GL context: its context, the font, and the OpenGL3 backend
// (compiled from Debian's example source against glad, see sandbox/CMakeLists.txt).
// Off-screen it draws the text layer; in a window also the panels (the window adds the
// GLFW platform backend itself).

namespace tether::render {

class ImGuiLayer {
 public:
  explicit ImGuiLayer(float fontPixels);
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;
  ~ImGuiLayer();

  // Starts a frame of width x height pixels; the window's platform backend, when there
  // is one, has already begun its own frame.
  void beginFrame(int width, int height);
  // Draws what the frame built into the bound framebuffer.
  void render();

  // The font size in pixels that reads well on a frame of this height (for slides).
  static float fontPixelsFor(int frameHeight);
};

}  // namespace tether::render
