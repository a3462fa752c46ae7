#pragma once
// A loaded scene: what the file says about itself, and the world it describes.

#include <optional>
#include <string>
#include <variant>

#include "physics/world/World.h"

namespace tether {

struct SceneInfo {
  std::string name;
  std::string description;
  int dimension = 2;
  std::optional<double> duration;  // seconds, when the scene gives one
};

struct Scene {
  SceneInfo info;
  std::variant<World<2>, World<3>> world;
};

}  // namespace tether
