# Writes OUTPUT, a C++ file holding every GLSL source in SHADER_DIR as a string, so the
# program needs no files beside it at run time. Run by the build whenever a shader changes.
file(GLOB shader_files RELATIVE ${SHADER_DIR} ${SHADER_DIR}/*.vert ${SHADER_DIR}/*.frag)
list(SORT shader_files)
set(body "// Generated from shaders/ by shaders/EmbedShaders.cmake: edit the .vert/.frag files.\n")
string(APPEND body "#include \"sandbox/render/ShaderSources.h\"\n\n#include <string>\n\n")
string(APPEND body "namespace tether::render {\n\nconst char* shaderSource(std::string_view name) {\n")
foreach(shader ${shader_files})
  file(READ ${SHADER_DIR}/${shader} text)
  string(APPEND body "  if (name == \"${shader}\") return R\"tether_glsl(${text})tether_glsl\";\n")
endforeach()
string(APPEND body "  return nullptr;\n}\n\n}  // namespace tether::render\n")
file(WRITE ${OUTPUT}.tmp "${body}")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
