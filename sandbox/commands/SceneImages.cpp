#include "sandbox/commands/SceneImages.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sandbox/render/Image.h"
#include "sandbox/render/RenderError.h"

namespace tether::sandbox {

namespace fs = std::filesystem;

TerrainBitmap readLevelImage(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw ImageUnavailable("cannot read '" + path + "': it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ImageUnavailable("cannot read '" + path + "': " + std::strerror(errno));
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const std::string data = bytes.str();
  // stb_image reads JPEG, BMP, GIF and more as well; a level is a PNG.
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  if (data.compare(0, signature.size(), signature) != 0) {
    throw ImageUnavailable("'" + path + "' is not a PNG image (it does not start with the PNG signature)");
  }
  render::Image image;
  try {
    image = render::decodePng(data, "'" + path + "'");
  } catch (const render::RenderError& e) {
    throw ImageUnavailable(e.what());
  }
  TerrainBitmap bitmap;
  bitmap.width = image.width;
  bitmap.height = image.height;
  bitmap.solid.resize(size_t(image.width) * size_t(image.height));
  // Image rows run from the top, the bitmap's from the bottom.
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t alpha = image.rgba[(size_t(y) * size_t(image.width) + size_t(x)) * 4 + 3];
      bitmap.setSolid(x, image.height - 1 - y, alpha >= 128);
    }
  }
  return bitmap;
}

ImageResolver imagesBesideScene(const std::string& scenePath) {
  const fs::path folder = fs::path(scenePath).parent_path();
  return [folder](const std::string& name) { return readLevelImage((folder / name).lexically_normal().string()); };
}

}  // namespace tether::sandbox
