#pragma once
// Loading the built-in scenes from assets/scenes for tests.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "physics/scene/SceneLoader.h"
#include "sandbox/commands/SceneImages.h"

namespace tether::testing {

inline std::string builtinScenePath(const std::string& id) {
  return std::string(TETHER_ASSET_DIR) + "/scenes/" + id + ".json";
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A scene file, with the images it names read from beside it.
inline Scene loadSceneFile(const std::string& path) {
  return loadScene(readFile(path), path, sandbox::imagesBesideScene(path));
}

inline Scene loadBuiltinScene(const std::string& id) { return loadSceneFile(builtinScenePath(id)); }

// A scene file whose world's settings (dt, gravity, solver) configure(settings) changes
// first: a scene run under a solver or setting of the test's own.
template <class Configure>
Scene loadSceneFileWith(const std::string& path, Configure configure) {
  Scene scene = loadSceneFile(path);
  std::visit(
      [&](auto& world) {
        auto settings = world.settings();
        configure(settings);
        world.setSettings(settings);
      },
      scene.world);
  return scene;
}

// Every scene in assets/scenes, by id, sorted.
inline std::vector<std::string> builtinSceneIds() {
  std::vector<std::string> ids;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(TETHER_ASSET_DIR) + "/scenes")) {
    if (entry.path().extension() == ".json") ids.push_back(entry.path().stem().string());
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace tether::testing
