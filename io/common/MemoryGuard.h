#pragma once
// Checks an allocation that a file header asks for against the memory this machine has, BEFORE
// allocating, so a lying or huge header gets a clear error instead of an out-of-memory kill.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace fivrs {

// MemAvailable from /proc/meminfo in bytes (nullopt where it cannot be read).
std::optional<std::uint64_t> availableMemoryBytes();

// 1999940000700000 -> "1.9 PB" (decimal units, rounded down so it never overstates, and
// independent of the locale: messages must not say "1,9 PB" on one machine and "1.9" on another).
std::string formatByteCount(std::uint64_t bytes);

// Product of dims times element size, or nullopt on overflow.
std::optional<std::uint64_t> checkedVolumeBytes(std::uint64_t nx, std::uint64_t ny, std::uint64_t nz, std::uint64_t elementSize);

// False with *error = "<source>: needs N of memory, M available; ..." when bytes does not fit.
bool checkAllocation(std::uint64_t bytes, const std::string& source, std::string* error);

}  // namespace fivrs
