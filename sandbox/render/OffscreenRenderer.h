#pragma once
// Frames without a window: an OSMesa context, the scene renderer, the text layer, and
// a frame target of a fixed size. render() returns the finished frame as an image.

#include <functional>
#include <memory>
#include <string>

#include "sandbox/render/Camera.h"
#include "sandbox/render/DrawList.h"
#include "sandbox/render/Image.h"

namespace tether::render {

class OffscreenContext;
class SceneRenderer;
class ImGuiLayer;
class FrameTarget;

class OffscreenRenderer {
 public:
  OffscreenRenderer(int width, int height);  // throws RenderError
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;
  ~OffscreenRenderer();

  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
  std::string rendererDescription() const;

  // panels, when given, adds ImGui windows to the frame before it is drawn.
  Image render(const DrawList& list, const Grid& grid, const Camera& camera,
               const std::function<void()>& panels = {});

 private:
  std::unique_ptr<OffscreenContext> context_;
  std::unique_ptr<SceneRenderer> scene_;
  std::unique_ptr<ImGuiLayer> imgui_;
  std::unique_ptr<FrameTarget> target_;
};

}  // namespace tether::render
