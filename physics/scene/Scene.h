#pragma once
// A loaded scene: what the file says about itself, and the world it describes.

#include <optional>
#include <string>
#include <variant>

#include "physics/world/World.h"

namespace tether {

// How the scene likes to be looked at (the renderer frames the scene when a field is
// absent). Not physics: the world never reads it.
struct CameraHint {
  std::optional<Eigen::Vector3d> center;  // looked-at point; 2D scenes have z = 0
  std::optional<double> height;           // 2D: visible height, metres
  std::optional<double> distance;         // 3D: eye distance from the centre, metres
  std::optional<double> yawDegrees;       // 3D: about +y, 0 looks along -z
  std::optional<double> pitchDegrees;     // 3D: positive looks down
};

struct SceneInfo {
  std::string name;
  std::string description;
  int dimension = 2;
  std::optional<double> duration;  // seconds, when the scene gives one
  CameraHint camera;
};

struct Scene {
  SceneInfo info;
  std::variant<World<2>, World<3>> world;
};

}  // namespace tether
