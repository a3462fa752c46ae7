#pragma once
// The one error a scene file can produce: which file, which field, what was expected.

#include <stdexcept>
#include <string>

namespace tether {

class SceneError : public std::runtime_error {
 public:
  SceneError(const std::string& file, const std::string& field, const std::string& problem)
      : std::runtime_error(file + (field.empty() ? "" : ": " + field) + ": " + problem),
        file_(file),
        field_(field) {}

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }  // e.g. "bodies[2].mass"

 private:
  std::string file_;
  std::string field_;
};

}  // namespace tether
