#pragma once
// The images a scene file names, read from beside it and decoded: the scene loader's
// ImageResolver (physics reads no files). A level image is a PNG (decoded by stb_image);
// a pixel at least half opaque (alpha >= 128) is a solid cell, and the image's top row is
// the level's top.

#include <string>

#include "physics/scene/SceneLoader.h"
#include "physics/terrain/TerrainBitmap.h"

namespace tether::sandbox {

// Resolves names relative to the folder of the scene file at scenePath.
ImageResolver imagesBesideScene(const std::string& scenePath);

// One PNG file as solid cells (cell size 1, origin 0: the loader places them). Throws
// ImageUnavailable naming the file and what is wrong.
TerrainBitmap readLevelImage(const std::string& path);

}  // namespace tether::sandbox
