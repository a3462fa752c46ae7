#include "sandbox/render/ShaderProgram.h"

#include <vector>

#include "sandbox/render/RenderError.h"
#include "sandbox/render/ShaderSources.h"

namespace tether::render {

namespace {

GLuint compileStage(GLenum stage, const std::string& name) {
  const char* source = shaderSource(name);
  if (!source) throw RenderError("no shader named '" + name + "' in shaders/");
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(size_t(std::max(length, 1)));
    glGetShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
    glDeleteShader(shader);
    throw RenderError("shaders/" + name + " does not compile: " + std::string(log.data()));
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& vertexName, const std::string& fragmentName) {
  const GLuint vertex = compileStage(GL_VERTEX_SHADER, vertexName);
  const GLuint fragment = compileStage(GL_FRAGMENT_SHADER, fragmentName);
  program_ = glCreateProgram();
  glAttachShader(program_, vertex);
  glAttachShader(program_, fragment);
  glLinkProgram(program_);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[1024] = {};
    glGetProgramInfoLog(program_, sizeof log, nullptr, log);
    glDeleteProgram(program_);
    throw RenderError("shaders " + vertexName + " + " + fragmentName + " do not link: " + log);
  }
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(program_); }

}  // namespace tether::render
