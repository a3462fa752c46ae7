#include "sandbox/render/ImGuiLayer.h"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "sandbox/render/RenderError.h"

namespace tether::render {

namespace {

// DejaVu Sans (Debian's fonts-dejavu-core) when installed, else ImGui's built-in font.
constexpr const char* fontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

}  // namespace

ImGuiLayer::ImGuiLayer(float fontPixels) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the user's folder; same frames every run
  io.LogFilename = nullptr;
  std::error_code ec;
  if (std::filesystem::exists(fontPath, ec)) {
    io.Fonts->AddFontFromFileTTF(fontPath, fontPixels);
  } else {
    ImFontConfig config;
    config.SizePixels = std::round(fontPixels);
    io.Fonts->AddFontDefault(&config);
  }
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 4.0f;
  style.FrameRounding = 3.0f;
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext();
    throw RenderError("Dear ImGui's OpenGL3 backend could not start");
  }
}

ImGuiLayer::~ImGuiLayer() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiLayer::beginFrame(int width, int height) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(width), float(height));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  if (io.DeltaTime <= 0.0f) io.DeltaTime = 1.0f / 60.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
}

void ImGuiLayer::render() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

float ImGuiLayer::fontPixelsFor(int frameHeight) {
  return std::clamp(std::round(float(frameHeight) / 40.0f), 13.0f, 40.0f);
}

}  // namespace tether::render
