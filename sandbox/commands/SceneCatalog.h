#pragma once
// The built-in scenes (assets/scenes/*.json) and turning a SCENE argument into a file.

#include <string>
#include <vector>

namespace tether::sandbox {

// $TETHER_ASSETS when set, else the source tree's assets/ folder.
std::string assetDirectory();

// Built-in scene ids (file names without .json), sorted.
std::vector<std::string> builtinSceneIds();

// SCENE is a path to a scene file or the id of a built-in scene. Throws CommandError.
std::string resolveScenePath(const std::string& scene);

// The largest file readTextFile reads by default.
constexpr size_t maxTextFileBytes = size_t(64) << 20;

// The whole file as text: a regular file (not a device or FIFO, which could block or
// never end) of at most maxBytes. Throws CommandError naming the file and the reason.
std::string readTextFile(const std::string& path, size_t maxBytes = maxTextFileBytes);

}  // namespace tether::sandbox
