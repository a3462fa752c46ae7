#include "sandbox/render/GlLoader.h"

#include <glad/gl.h>

#include <string>

#include "sandbox/render/RenderError.h"

namespace tether::render {

void loadGlFunctions(GlProcedureLookup lookup) {
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(lookup));
  if (version == 0) throw RenderError("could not load the OpenGL functions");
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
    throw RenderError("OpenGL 3.3 is needed, the context offers " +
                      std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
                      std::to_string(GLAD_VERSION_MINOR(version)));
  }
}

}  // namespace tether::render
