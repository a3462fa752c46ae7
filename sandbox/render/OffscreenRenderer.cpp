#include "sandbox/render/OffscreenRenderer.h"

#include <glad/gl.h>
#include <imgui.h>

#include "sandbox/render/FrameTarget.h"
#include "sandbox/render/ImGuiLayer.h"
#include "sandbox/render/OffscreenContext.h"
#include "sandbox/render/SceneRenderer.h"
#include "sandbox/render/TextLayer.h"

namespace tether::render {

OffscreenRenderer::OffscreenRenderer(int width, int height)
    : context_(std::make_unique<OffscreenContext>()),
      scene_(std::make_unique<SceneRenderer>()),
      imgui_(std::make_unique<ImGuiLayer>(ImGuiLayer::fontPixelsFor(height))),
      target_(std::make_unique<FrameTarget>(width, height)) {}

OffscreenRenderer::~OffscreenRenderer() {
  // GL objects go before the context that owns them.
  target_.reset();
  imgui_.reset();
  scene_.reset();
}

std::string OffscreenRenderer::rendererDescription() const {
  auto text = [](GLenum name) {
    const GLubyte* value = glGetString(name);
    return value ? std::string(reinterpret_cast<const char*>(value)) : std::string("?");
  };
  return text(GL_RENDERER) + ", " + text(GL_VERSION);
}

Image OffscreenRenderer::render(const DrawList& list, const Grid& grid, const Camera& camera,
                                const std::function<void()>& panels) {
  const int w = target_->width(), h = target_->height();
  target_->bindForScene();
  scene_->draw(list, grid, camera, w, h);
  target_->resolveAndBindForOverlay();
  imgui_->beginFrame(w, h);
  drawTextLayer(ImGui::GetBackgroundDrawList(), list, camera, w, h);
  if (panels) panels();
  imgui_->render();
  return target_->read();
}

}  // namespace tether::render
