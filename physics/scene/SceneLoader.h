#pragma once
// Scene files (JSON, see INTERFACE.md) to worlds.
//
// loadScene checks everything it reads and throws SceneError naming the file, the field
// and what was expected: bad JSON (with line and column), a wrong vector length, a
// negative mass, an unknown or duplicate body name, zero dt, an unknown type, a field
// it does not know.

#include <string>
#include <string_view>

#include "physics/scene/Scene.h"
#include "physics/scene/SceneError.h"

namespace tether {

// fileLabel names the source in error messages (usually the path it was read from).
Scene loadScene(std::string_view jsonText, const std::string& fileLabel);

}  // namespace tether
