// libFuzzer target (clang only, see CMakeLists.txt): arbitrary bytes as the YAML of a FIVRS/AMBF
// ADF volume file, through parseAdfText (yaml-cpp, then the `volumes:` / VOLUME block / images /
// dimensions checks readAdf applies). It must return true or false, never throw or crash, and
// what it accepts must satisfy the documented invariants.
//   build-fuzz/tests/fuzz_adf_yaml -max_len=16384 corpus/
#include <cstdint>
#include <string>

#include "io/adf/AdfStorage.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  fivrs::AdfVolumeInfo info;
  std::string error;
  if (!fivrs::parseAdfText(yaml, "/nonexistent-fuzz-base", &info, &error)) {
    if (error.empty()) __builtin_trap();  // a refusal always says why
    return 0;
  }
  for (double m : info.dimensionsM)
    if (!(m > 0) || m > 10) __builtin_trap();
  if (info.imageDir.rfind("/nonexistent-fuzz-base", 0) != 0 && (info.imageDir.empty() || info.imageDir[0] != '/'))
    __builtin_trap();  // relative paths start at the base folder
  return 0;
}
