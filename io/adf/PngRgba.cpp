#include "PngRgba.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace fivrs {
namespace {

// libpng reports errors by longjmp: the functions below that call it keep only trivially
// destructible locals between setjmp and the calls that may jump, and own their FILE* outside.
struct PngErrorText {
  char message[256] = "";
};

void onPngError(png_structp png, png_const_charp message) {
  auto* text = static_cast<PngErrorText*>(png_get_error_ptr(png));
  std::snprintf(text->message, sizeof text->message, "%s", message);
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}  // e.g. an unknown chunk: the pixels are fine

struct File {
  std::FILE* f = nullptr;
  File(const std::string& path, const char* mode) : f(std::fopen(path.c_str(), mode)) {}
  ~File() {
    if (f) std::fclose(f);
  }
  // Closes now, so that a write that fails at close (a full disk) is seen.
  bool close() {
    const bool ok = std::fclose(f) == 0;
    f = nullptr;
    return ok;
  }
};

bool isPng(std::FILE* f) {
  png_byte signature[8];
  return std::fread(signature, 1, sizeof signature, f) == sizeof signature &&
         png_sig_cmp(signature, 0, sizeof signature) == 0;
}

// Reads the header and, when `rows` is set, the pixels as RGBA 8 into rows[0..height).
// Returns false with libpng's message in *text.
bool decode(std::FILE* f, png_uint_32* width, png_uint_32* height, std::vector<uint8_t>* pixels, PngErrorText* text) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, text, onPngError, onPngWarning);
  if (!png) return std::snprintf(text->message, sizeof text->message, "out of memory"), false;
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rows;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    if (!text->message[0]) std::snprintf(text->message, sizeof text->message, "out of memory");
    return false;
  }
  png_init_io(png, f);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  int depth = 0, colourType = 0;
  png_get_IHDR(png, info, width, height, &depth, &colourType, nullptr, nullptr, nullptr);
  if (pixels) {
    const bool transparencyChunk = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
    if (colourType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (colourType == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (transparencyChunk) png_set_tRNS_to_alpha(png);
    if (depth == 16) png_set_strip_16(png);
    if (colourType == PNG_COLOR_TYPE_GRAY || colourType == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    if (!(colourType & PNG_COLOR_MASK_ALPHA) && !transparencyChunk) png_set_filler(png, 0xff, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    if (png_get_rowbytes(png, info) != std::size_t(*width) * 4)
      png_error(png, "unexpected row layout after conversion to RGBA");
    pixels->resize(std::size_t(*width) * std::size_t(*height) * 4);
    rows.resize(*height);
    for (png_uint_32 j = 0; j < *height; ++j) rows[j] = pixels->data() + std::size_t(j) * std::size_t(*width) * 4;
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

bool fail(std::string* error, const std::string& message) {
  if (error) *error = message;
  return false;
}

bool read(const std::string& path, RgbaImage* image, int* width, int* height, std::string* error) {
  File file(path, "rb");
  if (!file.f) return fail(error, path + ": cannot open the image (" + std::strerror(errno) + ")");
  if (!isPng(file.f)) return fail(error, path + ": not a PNG image");
  PngErrorText text;
  png_uint_32 w = 0, h = 0;
  if (!decode(file.f, &w, &h, image ? &image->pixels : nullptr, &text))
    return fail(error, path + ": cannot decode the image (" + text.message + ")");
  if (w > 1u << 20 || h > 1u << 20)
    return fail(error, path + ": the image claims " + std::to_string(w) + "x" + std::to_string(h) + " pixels");
  if (width) *width = int(w);
  if (height) *height = int(h);
  if (image) {
    image->width = int(w);
    image->height = int(h);
  }
  return true;
}

}  // namespace

bool readPngSize(const std::string& path, int* width, int* height, std::string* error) {
  return read(path, nullptr, width, height, error);
}

bool readPngRgba(const std::string& path, RgbaImage* image, std::string* error) {
  return read(path, image, nullptr, nullptr, error);
}

bool writePngRgba(const std::string& path, const RgbaImage& image, std::string* error) {
  const std::string what = path + ": cannot write the image";
  File file(path, "wb");
  if (!file.f) return fail(error, what + " (" + std::strerror(errno) + "); check the folder and its permissions");
  PngErrorText text;
  std::vector<png_const_bytep> rows(std::size_t(image.height));
  for (int j = 0; j < image.height; ++j) rows[std::size_t(j)] = image.row(j);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &text, onPngError, onPngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return fail(error, what + " (" + (text.message[0] ? text.message : "out of memory") + "); check free space");
  }
  png_init_io(png, file.f);
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGB_ALPHA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_rows(png, const_cast<png_bytepp>(rows.data()), png_uint_32(image.height));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::ferror(file.f) || !file.close()) return fail(error, what + "; check free space and permissions");
  return true;
}

}  // namespace fivrs
