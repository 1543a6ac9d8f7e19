#include "MemoryGuard.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace fivrs {

std::optional<std::uint64_t> availableMemoryBytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024;
  return std::nullopt;
}

std::string formatByteCount(std::uint64_t bytes) {
  if (bytes < 1000) return std::to_string(bytes) + " bytes";
  static const char* kUnits[] = {"kB", "MB", "GB", "TB", "PB", "EB"};
  double v = static_cast<double>(bytes) / 1000.0;
  int u = 0;
  while (v >= 1000.0 && u < 5) {
    v /= 1000.0;
    ++u;
  }
  // Rounded down so "1.9 PB" never overstates; to_chars because printf follows the locale.
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, std::floor(v * 10.0) / 10.0, std::chars_format::fixed, 1);
  return std::string(buf, r.ptr) + " " + kUnits[u];
}

std::optional<std::uint64_t> checkedVolumeBytes(std::uint64_t nx, std::uint64_t ny, std::uint64_t nz, std::uint64_t elementSize) {
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t total = elementSize;
  for (std::uint64_t n : {nx, ny, nz}) {
    if (n != 0 && total > max / n) return std::nullopt;
    total *= n;
  }
  return total;
}

bool checkAllocation(std::uint64_t bytes, const std::string& source, std::string* error) {
  const auto available = availableMemoryBytes();
  if (!available || bytes <= *available) return true;
  if (error)
    *error = source + ": needs " + formatByteCount(bytes) + " of memory but only " + formatByteCount(*available) +
             " is available; close other programs, or check that the file's header is right";
  return false;
}

}  // namespace fivrs
