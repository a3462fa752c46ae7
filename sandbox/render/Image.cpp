#include "sandbox/render/Image.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cstdlib>
#include <unordered_map>

#include "sandbox/render/RenderError.h"

namespace tether::render {

std::string encodePng(const Image& image) {
  // Filter 0 (none) and deflate level 2 encode a 1280x720 frame in about 18 ms instead
  // of 60 ms (stb's defaults: adaptive filter, level 8), for files about a third
  // larger: frames are written far more often than they are kept.
  stbi_write_force_png_filter = 0;
  stbi_write_png_compression_level = 2;
  // Frames are opaque, so the PNG holds RGB: a quarter fewer bytes to compress.
  std::vector<std::uint8_t> rgb(size_t(image.width) * size_t(image.height) * 3);
  for (size_t i = 0, j = 0; j < rgb.size(); i += 4, j += 3) {
    rgb[j] = image.rgba[i];
    rgb[j + 1] = image.rgba[i + 1];
    rgb[j + 2] = image.rgba[i + 2];
  }
  std::string bytes;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
  };
  if (!stbi_write_png_to_func(append, &bytes, image.width, image.height, 3, rgb.data(), image.width * 3)) {
    throw RenderError("could not encode a " + std::to_string(image.width) + "x" +
                      std::to_string(image.height) + " PNG");
  }
  return bytes;
}

Image decodePng(const std::string& bytes, const std::string& label) {
  int width = 0, height = 0, channels = 0;
  stbi_uc* data = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()),
                                        &width, &height, &channels, 4);
  if (!data) throw RenderError(label + ": not a PNG image (" + stbi_failure_reason() + ")");
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(data, data + size_t(width) * size_t(height) * 4);
  stbi_image_free(data);
  return image;
}

ImageDifference compareImages(const Image& a, const Image& b) {
  ImageDifference d;
  d.sameSize = a.width == b.width && a.height == b.height && a.rgba.size() == b.rgba.size();
  if (!d.sameSize || a.rgba.empty()) return d;
  long long total = 0;
  size_t pixelsOff = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    int pixelMax = 0;
    for (size_t c = 0; c < 4; ++c) {
      const int diff = std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
      total += diff;
      pixelMax = std::max(pixelMax, diff);
    }
    d.maxChannelDifference = std::max(d.maxChannelDifference, pixelMax);
    if (pixelMax > 16) ++pixelsOff;
  }
  d.meanChannelDifference = double(total) / double(a.rgba.size());
  d.fractionOfPixelsOff = double(pixelsOff) / double(a.rgba.size() / 4);
  return d;
}

ImageContent describeContent(const Image& image) {
  ImageContent content;
  if (image.rgba.empty()) return content;
  std::unordered_map<std::uint32_t, size_t> counts;
  size_t mostCommon = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4) {
    const std::uint32_t colour = std::uint32_t(image.rgba[i]) | std::uint32_t(image.rgba[i + 1]) << 8 |
                                 std::uint32_t(image.rgba[i + 2]) << 16 | std::uint32_t(image.rgba[i + 3]) << 24;
    size_t& count = counts[colour];
    ++count;
    mostCommon = std::max(mostCommon, count);
  }
  content.distinctColours = int(std::min<size_t>(counts.size(), 4096));
  content.fractionOfMostCommon = double(mostCommon) / double(image.rgba.size() / 4);
  return content;
}

}  // namespace tether::render
