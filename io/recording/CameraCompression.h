#pragma once
// How the recording cameras' frames are compressed (ChunkCompressor.h has the codecs and what
// readers need for each). Header only.
#include <string>

namespace fivrs::recording {

enum class CameraCompression { Deflate, Lz4, None };
// What a session records its cameras with unless told otherwise: LZ4, about 30 % of deflate's
// CPU for about 30 % more bytes (VisionWriter.h, io/recording/README.md).
constexpr CameraCompression kDefaultCameraCompression = CameraCompression::Lz4;
// "deflate", "lz4", "none"; parse returns false for another word. Inline: the session's option
// parser uses them without linking the recorder.
inline std::string compressionName(CameraCompression c) {
  switch (c) {
    case CameraCompression::Deflate: return "deflate";
    case CameraCompression::Lz4: return "lz4";
    case CameraCompression::None: return "none";
  }
  return "none";
}

inline bool parseCompression(const std::string& word, CameraCompression* out) {
  for (CameraCompression c : {CameraCompression::Deflate, CameraCompression::Lz4, CameraCompression::None})
    if (word == compressionName(c)) {
      *out = c;
      return true;
    }
  return false;
}

}  // namespace fivrs::recording
