#include "sandbox/commands/SceneCatalog.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sandbox/commands/CommandError.h"
#include "sandbox/commands/Spelling.h"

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

// Why a path cannot be read as a file, or "" when it can be tried: follows symbolic links,
// so a loop or a link to nothing is named as such.
static std::string unreadableReason(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec) {
    if (ec == std::errc::too_many_symbolic_link_levels) return "a loop of symbolic links";
    if (fs::is_symlink(fs::symlink_status(path, ec))) return "a symbolic link to nothing";
    return ec == std::errc::no_such_file_or_directory ? "no such file" : ec.message();
  }
  if (fs::is_directory(status)) return "it is a directory";
  if (!fs::is_regular_file(status)) return "not a regular file (a device, FIFO or socket)";
  return "";
}

std::string resolveScenePath(const std::string& scene) {
  std::error_code ec;
  const bool looksLikePath = scene.find('/') != std::string::npos || fs::path(scene).has_extension();
  if (fs::exists(fs::symlink_status(scene, ec))) return scene;
  const fs::path builtin = sceneDirectory() / (scene + ".json");
  if (!looksLikePath && fs::exists(builtin, ec)) return builtin.string();
  if (looksLikePath) throw CommandError("cannot read scene file '" + scene + "': " + unreadableReason(scene));
  throw CommandError("no scene file '" + scene + "' and no built-in scene of that name (see `sandbox list`)" +
                     didYouMean(scene, builtinSceneIds()));
}

std::string readTextFile(const std::string& path, size_t maxBytes) {
  if (const std::string reason = unreadableReason(path); !reason.empty()) {
    throw CommandError("cannot read '" + path + "': " + reason);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CommandError("cannot read '" + path + "': " + systemErrorText());
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, size_t(in.gcount()));
    if (text.size() > maxBytes) {
      throw CommandError("cannot read '" + path + "': larger than " + std::to_string(maxBytes >> 20) +
                         " MB (a scene file this size is a mistake; generators make long chains short)");
    }
  }
  if (in.bad()) throw CommandError("cannot read '" + path + "': " + systemErrorText());
  return text;
}

}  // namespace tether::sandbox
