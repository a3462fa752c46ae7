#include "sandbox/drawing/OffscreenFrames.h"

#include "sandbox/commands/CommandError.h"
#include "sandbox/render/RenderError.h"

namespace tether::sandbox {

OffscreenFrames::OffscreenFrames(const FrameSettings& settings) {
  try {
    renderer_ = std::make_unique<render::OffscreenRenderer>(settings.width, settings.height);
  } catch (const render::RenderError& e) {
    throw CommandError(std::string("off-screen rendering (OSMesa) failed: ") + e.what());
  }
}

render::Image OffscreenFrames::render(const render::DrawList& list, const FrameView& view,
                                      const std::function<void()>& panels) {
  try {
    return renderer_->render(list, view.grid, view.camera, panels);
  } catch (const render::RenderError& e) {
    throw CommandError(std::string("rendering a frame failed: ") + e.what());
  }
}

}  // namespace tether::sandbox
