#pragma once
// Decodes one JPEG 2000 frame (a codestream, or a JP2 file as some writers embed) with
// OpenJPEG, from memory.
//
// Why not GDCM's codec: GDCM 3.0.21 (Debian 12) wraps the same OpenJPEG but asserts (aborts the
// process) when a codestream's header does not parse, and writes past its buffer when the SIZ
// marker disagrees with Rows/Columns/BitsAllocated (CVE-2024-22373). A viewer must survive any
// file, so the codestream is checked against the DICOM header before decoding, and the decoded
// image again before a single sample is copied.
#include <cstddef>
#include <cstdint>
#include <string>

namespace fivrs::dicom {

class Jpeg2000Decoder {
 public:
  // Decodes `size` bytes into `out`: columns x rows samples as BitsAllocated-wide words in
  // native byte order (sign-extended when *isSigned). False with *why (what is wrong with the
  // stream) when the stream is broken or does not match the header (one component, the given
  // size, a precision that fits bitsAllocated).
  static bool decode(const uint8_t* data, std::size_t size, int columns, int rows,
                     int bitsAllocated, void* out, bool* isSigned, std::string* why);
};

}  // namespace fivrs::dicom
