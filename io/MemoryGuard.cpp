#include "MemoryGuard.h"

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

std::string humanBytes(double bytes) {
  static const char* kUnits[] = {"bytes", "KB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) { bytes /= 1000.0; ++u; }
  char buf[32];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.1f %s", bytes, kUnits[u]);
  return buf;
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
    *error = source + ": needs " + humanBytes(double(bytes)) + " of memory but only " + humanBytes(double(*available)) +
             " is available; close other programs, or check that the file's header is right";
  return false;
}

}  // namespace fivrs
