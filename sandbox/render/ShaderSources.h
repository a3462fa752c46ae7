#pragma once
// The GLSL sources of shaders/, embedded at build time (shaders/EmbedShaders.cmake).

#include <string_view>

namespace tether::render {

// The source of shaders/<name> (for example "mesh.vert"), or nullptr if there is none.
const char* shaderSource(std::string_view name);

}  // namespace tether::render
