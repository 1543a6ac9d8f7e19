#include "Jpeg2000Decoder.h"

#include <algorithm>
#include <cstring>

#include <openjpeg.h>

namespace fivrs::dicom {

namespace {

struct MemoryStream {
  const uint8_t* data;
  std::size_t size;
  std::size_t pos;
};

OPJ_SIZE_T readMemory(void* buffer, OPJ_SIZE_T n, void* user) {
  auto* m = static_cast<MemoryStream*>(user);
  if (m->pos >= m->size) return static_cast<OPJ_SIZE_T>(-1);
  n = std::min<OPJ_SIZE_T>(n, m->size - m->pos);
  std::memcpy(buffer, m->data + m->pos, n);
  m->pos += n;
  return n;
}

OPJ_OFF_T skipMemory(OPJ_OFF_T n, void* user) {
  auto* m = static_cast<MemoryStream*>(user);
  if (n < 0) {
    const auto back = std::min<std::size_t>(m->pos, static_cast<std::size_t>(-n));
    m->pos -= back;
    return -static_cast<OPJ_OFF_T>(back);
  }
  const auto ahead = std::min<std::size_t>(m->size - m->pos, static_cast<std::size_t>(n));
  m->pos += ahead;
  return static_cast<OPJ_OFF_T>(ahead);
}

OPJ_BOOL seekMemory(OPJ_OFF_T n, void* user) {
  auto* m = static_cast<MemoryStream*>(user);
  if (n < 0 || static_cast<std::size_t>(n) > m->size) return OPJ_FALSE;
  m->pos = static_cast<std::size_t>(n);
  return OPJ_TRUE;
}

// OpenJPEG reports through callbacks; keep the last error for our message, print nothing.
void quiet(const char*, void*) {}
void keepError(const char* msg, void* user) {
  std::string& s = *static_cast<std::string*>(user);
  s = msg ? msg : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
}

// The SIZ marker (ISO 15444-1 A.5.1) against the header: rejects, before any allocation, a
// stream that declares another size (memory bombs included), several components, subsampling
// or more bits than BitsAllocated.
bool sizMatches(const uint8_t* b, std::size_t n, int columns, int rows, int bitsAllocated,
                std::string* why) {
  const std::size_t end = std::min<std::size_t>(n, 4096);
  std::size_t p = 0;
  while (p + 4 <= end && !(b[p] == 0xFF && b[p + 1] == 0x4F && b[p + 2] == 0xFF && b[p + 3] == 0x51)) ++p;
  const std::size_t siz = p + 4;  // Lsiz
  if (p + 4 > end || siz + 41 > n) {
    *why = "the JPEG 2000 codestream has no SIZ header";
    return false;
  }
  auto u16 = [&](std::size_t o) { return static_cast<unsigned long>(b[o] << 8 | b[o + 1]); };
  auto u32 = [&](std::size_t o) { return u16(o) << 16 | u16(o + 2); };
  const unsigned long width = u32(siz + 4) - std::min(u32(siz + 4), u32(siz + 12));
  const unsigned long height = u32(siz + 8) - std::min(u32(siz + 8), u32(siz + 16));
  const unsigned long components = u16(siz + 36);
  const unsigned long precision = (b[siz + 38] & 0x7Fu) + 1u;
  const bool ok = u16(siz) == 38 + 3 * components && components == 1 &&
                  width == static_cast<unsigned long>(columns) &&
                  height == static_cast<unsigned long>(rows) &&
                  precision <= static_cast<unsigned long>(bitsAllocated) && b[siz + 39] == 1 &&
                  b[siz + 40] == 1 && u32(siz + 20) > 0 && u32(siz + 24) > 0;
  if (!ok)
    *why = "the JPEG 2000 codestream (" + std::to_string(width) + "x" + std::to_string(height) +
           ", " + std::to_string(components) + " component(s), " + std::to_string(precision) +
           " bits) does not match the header (" + std::to_string(columns) + "x" +
           std::to_string(rows) + ", 1 component, " + std::to_string(bitsAllocated) + " bits)";
  return ok;
}

template <typename Word> void store(const OPJ_INT32* src, std::size_t n, void* out) {
  Word* dst = static_cast<Word*>(out);
  for (std::size_t i = 0; i < n; ++i) dst[i] = static_cast<Word>(src[i]);
}

}  // namespace

bool Jpeg2000Decoder::decode(const uint8_t* data, std::size_t size, int columns, int rows,
                             int bitsAllocated, void* out, bool* isSigned, std::string* why) {
  if (!sizMatches(data, size, columns, rows, bitsAllocated, why)) return false;
  static const uint8_t jp2Signature[12] = {0, 0, 0, 0x0C, 0x6A, 0x50, 0x20, 0x20, 0x0D, 0x0A, 0x87, 0x0A};
  const bool jp2 = size >= 12 && std::memcmp(data, jp2Signature, 12) == 0;

  MemoryStream mem{data, size, 0};
  opj_stream_t* stream = opj_stream_default_create(OPJ_TRUE);
  opj_codec_t* codec = opj_create_decompress(jp2 ? OPJ_CODEC_JP2 : OPJ_CODEC_J2K);
  opj_image_t* image = nullptr;
  std::string error;
  bool ok = stream && codec;
  if (ok) {
    opj_stream_set_user_data(stream, &mem, nullptr);
    opj_stream_set_user_data_length(stream, size);
    opj_stream_set_read_function(stream, readMemory);
    opj_stream_set_skip_function(stream, skipMemory);
    opj_stream_set_seek_function(stream, seekMemory);
    opj_set_info_handler(codec, quiet, nullptr);
    opj_set_warning_handler(codec, quiet, nullptr);
    opj_set_error_handler(codec, keepError, &error);
    opj_dparameters_t params;
    opj_set_default_decoder_parameters(&params);
    ok = opj_setup_decoder(codec, &params) && opj_read_header(stream, codec, &image) &&
         opj_decode(codec, stream, image) && opj_end_decompress(codec, stream);
  }
  if (ok) {
    const opj_image_comp_t* c = image->numcomps == 1 ? &image->comps[0] : nullptr;
    ok = c && c->data && c->w == static_cast<OPJ_UINT32>(columns) &&
         c->h == static_cast<OPJ_UINT32>(rows) && c->dx == 1 && c->dy == 1 &&
         c->prec >= 1 && c->prec <= static_cast<OPJ_UINT32>(bitsAllocated);
    if (!ok) {
      error = "the decoded JPEG 2000 image does not match the header";
    } else {
      const std::size_t n = static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows);
      *isSigned = c->sgnd != 0;
      switch (bitsAllocated) {
        case 8: *isSigned ? store<int8_t>(c->data, n, out) : store<uint8_t>(c->data, n, out); break;
        case 16: *isSigned ? store<int16_t>(c->data, n, out) : store<uint16_t>(c->data, n, out); break;
        default: *isSigned ? store<int32_t>(c->data, n, out) : store<uint32_t>(c->data, n, out); break;
      }
    }
  }
  if (image) opj_image_destroy(image);
  if (codec) opj_destroy_codec(codec);
  if (stream) opj_stream_destroy(stream);
  if (!ok) *why = "JPEG 2000 decoding failed" + (error.empty() ? std::string() : ": " + error);
  return ok;
}

}  // namespace fivrs::dicom
