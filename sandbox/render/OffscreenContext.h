#pragma once
// An OpenGL 3.3 core context without a window or display (OSMesa, Mesa's llvmpipe on
// the CPU). Frames are drawn into framebuffer objects (FrameTarget), so the context's
// own buffer is a token 16x16. The only file that includes GL/osmesa.h, which pulls in
// GL/gl.h and would clash with glad.

#include <memory>

namespace tether::render {

class OffscreenContext {
 public:
  OffscreenContext();  // creates, makes current and loads GL; throws RenderError
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;
  ~OffscreenContext();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace tether::render
