#pragma once
// The off-screen renderer as the commands use it: created for one frame size, it turns
// a draw list and a view into an image, and reports any graphics failure as a
// CommandError (one line, exit status 1).

#include <functional>
#include <memory>

#include "sandbox/drawing/FrameOptions.h"
#include "sandbox/drawing/FrameView.h"
#include "sandbox/render/Image.h"
#include "sandbox/render/OffscreenRenderer.h"

namespace tether::sandbox {

class OffscreenFrames {
 public:
  explicit OffscreenFrames(const FrameSettings& settings);
  render::Image render(const render::DrawList& list, const FrameView& view,
                       const std::function<void()>& panels = {});
  std::string rendererDescription() const { return renderer_->rendererDescription(); }

 private:
  std::unique_ptr<render::OffscreenRenderer> renderer_;
};

}  // namespace tether::sandbox
