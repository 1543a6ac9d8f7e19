// libFuzzer target (clang only, see CMakeLists.txt): arbitrary bytes through the NRRD header
// parser, the field interpretation and the axis/geometry layout, then through the whole reader
// as a file, so payload decoding and the lying-header checks are fuzzed too.
//   build/tests/fuzz_nrrd_header -max_len=8192 corpus/
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "io/nrrd/NrrdDataReader.h"
#include "io/nrrd/NrrdHeader.h"
#include "io/nrrd/NrrdLayout.h"
#include "io/nrrd/NrrdReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fivrs::NrrdHeaderText text;
  fivrs::NrrdInfo info;
  fivrs::NrrdLayout layout;
  std::string why;
  if (!fivrs::parseNrrdHeaderText(reinterpret_cast<const char*>(data), size, true, &text, &why) ||
      !fivrs::interpretNrrdHeader(text, &info, &why) || !fivrs::computeNrrdLayout(info, &layout, &why))
    return 0;
  // The reader refuses only what exceeds available memory; keep the fuzzer under its RSS limit.
  double bytes = static_cast<double>(info.elementSize());
  for (std::uint64_t s : info.sizes) bytes *= static_cast<double>(s);
  if (bytes > 64.0 * 1024 * 1024) return 0;
  static const std::string path = "/tmp/fuzz_nrrd_header_" + std::to_string(::getpid()) + ".nrrd";
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    const fivrs::LoadResult r = fivrs::readNrrd(path);
    if (!r.ok() && r.error.rfind(path, 0) != 0) __builtin_trap();  // every error names the file
  }
  return 0;
}
