#include "sandbox/SceneCatalog.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sandbox/CommandError.h"

namespace tether::sandbox {

namespace fs = std::filesystem;

std::string assetDirectory() {
  if (const char* fromEnvironment = std::getenv("TETHER_ASSETS"); fromEnvironment && *fromEnvironment) {
    return fromEnvironment;
  }
  return TETHER_ASSET_DIR;
}

static fs::path sceneDirectory() { return fs::path(assetDirectory()) / "scenes"; }

std::vector<std::string> builtinSceneIds() {
  std::vector<std::string> ids;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(sceneDirectory(), ec)) {
    if (entry.path().extension() == ".json") ids.push_back(entry.path().stem().string());
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::string resolveScenePath(const std::string& scene) {
  std::error_code ec;
  if (fs::exists(scene, ec)) return scene;
  const fs::path builtin = sceneDirectory() / (scene + ".json");
  if (scene.find('/') == std::string::npos && fs::exists(builtin, ec)) return builtin.string();
  throw CommandError("no scene file '" + scene +
                     "' and no built-in scene of that name (see `sandbox list`)");
}

std::string readTextFile(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw CommandError("cannot read '" + path + "': it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CommandError("cannot read '" + path + "': " + systemErrorText());
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw CommandError("cannot read '" + path + "': " + systemErrorText());
  return text.str();
}

}  // namespace tether::sandbox
