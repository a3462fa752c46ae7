#pragma once
// A linked GLSL program from two of the embedded sources in shaders/.

#include <glad/gl.h>

#include <string>

namespace tether::render {

class ShaderProgram {
 public:
  // Throws RenderError with the compiler's log when a stage does not compile or link.
  ShaderProgram(const std::string& vertexName, const std::string& fragmentName);
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;
  ~ShaderProgram();

  void use() const { glUseProgram(program_); }
  GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

 private:
  GLuint program_ = 0;
};

}  // namespace tether::render
