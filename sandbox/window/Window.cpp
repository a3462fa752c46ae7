#include "sandbox/window/Window.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

#include <algorithm>
#include <cstdlib>

#include "sandbox/render/GlLoader.h"
#include "sandbox/render/RenderError.h"

namespace tether::window {

namespace {

double scrollThisFrame = 0.0;

void onScroll(GLFWwindow* window, double xOffset, double yOffset) {
  ImGui_ImplGlfw_ScrollCallback(window, xOffset, yOffset);
  if (!ImGui::GetIO().WantCaptureMouse) scrollThisFrame += yOffset;
}

}  // namespace

bool displayAvailable() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 && *x11) || (wayland && *wayland);
}

Window::Window(const std::string& title, int width, int height, float uiScale) {
  if (!displayAvailable() || !glfwInit()) {
    throw render::RenderError("no display to open a window on");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw render::RenderError("GLFW could not open a window with OpenGL 3.3 core");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  try {
    render::loadGlFunctions(reinterpret_cast<render::GlProcedureLookup>(&glfwGetProcAddress));
    int framebufferHeight = height;
    glfwGetFramebufferSize(window_, &width, &framebufferHeight);
    float contentScale = 1.0f, unused = 1.0f;
    glfwGetWindowContentScale(window_, &contentScale, &unused);
    const float scale = uiScale * std::max(contentScale, 1.0f);
    fontPixels_ = render::ImGuiLayer::fontPixelsFor(framebufferHeight) * scale;
    imgui_ = std::make_unique<render::ImGuiLayer>(fontPixels_);
    ImGui::GetStyle().ScaleAllSizes(scale);
  } catch (...) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw;
  }
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  glfwSetScrollCallback(window_, onScroll);
  glfwGetCursorPos(window_, &lastX_, &lastY_);
  lastFrameTime_ = glfwGetTime();
}

Window::~Window() {
  ImGui_ImplGlfw_Shutdown();
  imgui_.reset();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }

void Window::framebufferSize(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

WindowInput Window::beginFrame() {
  scrollThisFrame = 0.0;
  glfwPollEvents();
  const double now = glfwGetTime();
  frameSeconds_ = now - lastFrameTime_;
  lastFrameTime_ = now;
  ImGui_ImplGlfw_NewFrame();
  int width = 0, height = 0;
  framebufferSize(width, height);
  imgui_->beginFrame(width, height);

  WindowInput input;
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window_, &x, &y);
  const ImGuiIO& io = ImGui::GetIO();
  input.mouseX = float(x);
  input.mouseY = float(y);
  const bool leftDown = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  input.leftReleased = leftWasDown_ && !leftDown;
  leftWasDown_ = leftDown;
  if (!io.WantCaptureMouse) {
    const float dx = float(x - lastX_), dy = float(y - lastY_);
    input.leftDown = leftDown;
    input.leftPressed = leftDown && ImGui::IsMouseClicked(ImGuiMouseButton_Left);
    if (leftDown) {
      input.dragX = dx;
      input.dragY = dy;
    }
    if (glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
        glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS) {
      input.panX = dx;
      input.panY = dy;
    }
    input.scroll = float(scrollThisFrame);
  }
  lastX_ = x;
  lastY_ = y;
  if (!io.WantCaptureKeyboard) {
    // ImGui 1.86 indexes keys by the platform's key codes (GLFW's here).
    input.togglePlay = ImGui::IsKeyPressed(GLFW_KEY_SPACE, false);
    input.stepOnce = ImGui::IsKeyPressed(GLFW_KEY_RIGHT) || ImGui::IsKeyPressed(GLFW_KEY_S);
    input.restart = ImGui::IsKeyPressed(GLFW_KEY_R, false);
    input.stepBack = ImGui::IsKeyPressed(GLFW_KEY_BACKSPACE) || ImGui::IsKeyPressed(GLFW_KEY_B);
    input.toggleRecording = ImGui::IsKeyPressed(GLFW_KEY_V, false);
    input.reload = ImGui::IsKeyPressed(GLFW_KEY_L, false);
    auto held = [](int key) { return ImGui::IsKeyDown(key) ? 1.0f : 0.0f; };
    input.swing = held(GLFW_KEY_D) - held(GLFW_KEY_A);
    input.reel = held(GLFW_KEY_Q) - held(GLFW_KEY_W);
    input.aim = held(GLFW_KEY_UP) - held(GLFW_KEY_DOWN);
    input.fire = ImGui::IsKeyPressed(GLFW_KEY_F, false);
    input.explode = ImGui::IsKeyPressed(GLFW_KEY_E, false);
  }
  return input;
}

void Window::drawUi() { imgui_->render(); }

void Window::present() { glfwSwapBuffers(window_); }

}  // namespace tether::window
