#pragma once
// A failure of the graphics stack (no OpenGL 3.3, a shader that does not compile, no
// display): the sandbox reports it as one line and exits.

#include <stdexcept>
#include <string>

namespace tether::render {

class RenderError : public std::runtime_error {
 public:
  explicit RenderError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tether::render
