#pragma once
// An RGBA image, 8 bits per channel, rows from the top. PNG encoding and decoding
// (stb), and the two checks the render tests use: a difference metric against a golden
// image, and whether a frame shows anything at all.

#include <cstdint>
#include <string>
#include <vector>

namespace tether::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4
};

// PNG file contents.
std::string encodePng(const Image& image);
// Throws RenderError (naming label) when bytes are not a PNG.
Image decodePng(const std::string& bytes, const std::string& label);

// How far apart two images of the same size are. Different sizes: sameSize false.
struct ImageDifference {
  bool sameSize = false;
  int maxChannelDifference = 0;        // 0..255
  double meanChannelDifference = 0.0;  // over every channel of every pixel
  double fractionOfPixelsOff = 0.0;    // pixels with any channel more than 16 apart
  bool identical() const { return sameSize && maxChannelDifference == 0; }
};
ImageDifference compareImages(const Image& a, const Image& b);

// What a frame holds: a blank or all-one-colour frame (a failed draw, a missing
// shader, a camera looking at nothing) has one colour, or nearly every pixel the same.
struct ImageContent {
  int distinctColours = 0;             // counted up to 4096
  double fractionOfMostCommon = 0.0;   // share of the most common colour
  bool looksEmpty() const { return distinctColours < 16 || fractionOfMostCommon > 0.995; }
};
ImageContent describeContent(const Image& image);

}  // namespace tether::render
