#pragma once
// Scene files (JSON, see INTERFACE.md) to worlds.
//
// loadScene checks everything it reads and throws SceneError naming the file, the field
// and what was expected: bad JSON (with line and column), a wrong vector length, a
// negative mass, an unknown or duplicate body name, zero dt, an unknown type, a field
// it does not know.

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "physics/scene/Scene.h"
#include "physics/scene/SceneError.h"
#include "physics/terrain/TerrainBitmap.h"

namespace tether {

// Physics reads no files: the images a scene names (a terrain's level) are read and
// decoded by the loader's caller. An ImageResolver gets the name as the scene file gives
// it (relative to the scene file) and returns its pixels as solid cells (width, height
// and solid; an opaque pixel is solid), or throws ImageUnavailable saying what is wrong
// ("cannot read 'levels/x.png': No such file or directory", "not a PNG image"). The
// loader places the cells (cell size, origin) and names the scene file and field in the
// error it reports.
class ImageUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
using ImageResolver = std::function<TerrainBitmap(const std::string& name)>;

// fileLabel names the source in error messages (usually the path it was read from).
// Without a resolver, a scene with a terrain is an error.
Scene loadScene(std::string_view jsonText, const std::string& fileLabel, const ImageResolver& images = {});

}  // namespace tether
