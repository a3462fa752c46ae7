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

// Levenshtein distance: insertions, deletions and substitutions from a to b.
static size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> previous(b.size() + 1), current(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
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
  const bool looksLikePath = scene.find('/') != std::string::npos || fs::path(scene).has_extension();
  if (!looksLikePath && fs::exists(builtin, ec)) return builtin.string();
  if (looksLikePath) throw CommandError("cannot read scene file '" + scene + "': no such file");
  std::string suggestion;
  size_t closest = 3;  // suggest only names within two edits
  for (const std::string& id : builtinSceneIds()) {
    const size_t distance = editDistance(scene, id);
    if (distance < closest) {
      closest = distance;
      suggestion = "; did you mean '" + id + "'?";
    }
  }
  throw CommandError("no scene file '" + scene +
                     "' and no built-in scene of that name (see `sandbox list`)" + suggestion);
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
