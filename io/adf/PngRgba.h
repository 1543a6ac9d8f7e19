#pragma once
// PNG slices of an ADF label stack, read and written through libpng as 8-bit RGBA. The stored
// values are kept exactly (no gamma or colour-space conversion): in a label stack a colour is a
// segment's identity. Palette, grey, 16-bit and transparency-chunk files are expanded to RGBA as
// an image viewer would show them.
#include <cstdint>
#include <string>
#include <vector>

namespace fivrs {

struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // rows top to bottom, 4 bytes a pixel: R, G, B, A
  const uint8_t* row(int j) const { return pixels.data() + std::size_t(j) * std::size_t(width) * 4; }
  uint8_t* row(int j) { return pixels.data() + std::size_t(j) * std::size_t(width) * 4; }
};

// The image's size from its header alone. False with "<path>: <what is wrong>" in *error.
bool readPngSize(const std::string& path, int* width, int* height, std::string* error);
bool readPngRgba(const std::string& path, RgbaImage* image, std::string* error);
bool writePngRgba(const std::string& path, const RgbaImage& image, std::string* error);

}  // namespace fivrs
