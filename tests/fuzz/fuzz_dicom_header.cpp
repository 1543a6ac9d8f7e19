// libFuzzer target (clang only, see CMakeLists.txt): arbitrary bytes as a DICOM file through the
// header pass of the reader (io/dicom/DicomScanner::readHeader with DCMTK, uninstrumented): the
// sniffing of bare data sets, the pixel description, NumberOfFrames against the pixel data
// present and the enhanced multi-frame functional groups. Invariants checked on every input: a
// readable image has frames of some bytes, never more of them than its file can hold, and one
// DicomFrame per frame.
//   build-fuzz/tests/fuzz_dicom_header -max_len=16384 corpus/
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "io/dicom/DicomScanner.h"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "fuzz_dicom_header: %s %s\n", what, detail.c_str());
  __builtin_trap();
}

// The scratch file of this process (DCMTK reads files), removed when it exits.
struct TempFile {
  std::string path = "/tmp/fuzz_dicom_header_" + std::to_string(::getpid()) + ".dcm";
  ~TempFile() { std::remove(path.c_str()); }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const TempFile file;
  std::FILE* f = std::fopen(file.path.c_str(), "wb");
  if (!f) fail("cannot write", file.path);
  const bool written = std::fwrite(data, 1, size, f) == size;
  std::fclose(f);
  if (!written) fail("cannot write", file.path);

  const fivrs::dicom::DicomFile h = fivrs::dicom::DicomScanner::readHeader(file.path, true);
  if (!h.ok() || !h.hasPixelData || !h.notAnImage.empty()) return 0;
  if (h.frames.size() != static_cast<std::size_t>(h.numberOfFrames))
    fail("frames do not match NumberOfFrames", std::to_string(h.frames.size()) + " vs " + std::to_string(h.numberOfFrames));
  // A file of `size` bytes holds at most size / frameBytes native frames (plus a partial one),
  // or one fragment per 8 bytes (item tags) when encapsulated; 1032:1 for deflate.
  const std::uint64_t frame = h.frameBytes();
  if (frame == 0) fail("a readable image with frames of 0 bytes");
  const std::uint64_t bound = h.encapsulated ? size / 8 + 1 : (static_cast<std::uint64_t>(size) * 1032) / frame + 1;
  if (h.numberOfFrames > 1 && static_cast<std::uint64_t>(h.numberOfFrames) > bound)
    fail("more frames than the file can hold", std::to_string(h.numberOfFrames));
  return 0;
}
