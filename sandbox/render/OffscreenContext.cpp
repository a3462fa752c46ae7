#include "sandbox/render/OffscreenContext.h"

#include <GL/osmesa.h>

#include <vector>

#include "sandbox/render/GlLoader.h"
#include "sandbox/render/RenderError.h"

namespace tether::render {

struct OffscreenContext::State {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer = std::vector<unsigned char>(16 * 16 * 4);
};

OffscreenContext::OffscreenContext() : state_(std::make_unique<State>()) {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  state_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!state_->context) throw RenderError("OSMesa could not create an OpenGL 3.3 core context");
  if (!OSMesaMakeCurrent(state_->context, state_->buffer.data(), GL_UNSIGNED_BYTE, 16, 16)) {
    OSMesaDestroyContext(state_->context);
    throw RenderError("OSMesa could not make its context current");
  }
  loadGlFunctions(reinterpret_cast<GlProcedureLookup>(&OSMesaGetProcAddress));
}

OffscreenContext::~OffscreenContext() {
  if (state_->context) OSMesaDestroyContext(state_->context);
}

}  // namespace tether::render
