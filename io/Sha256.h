#pragma once
#include <cstddef>
#include <string>

namespace fivrs {
// Lower-case hex SHA-256 of a byte range (Qt's implementation; no Qt types leak out).
std::string sha256Hex(const void* data, std::size_t size);
}  // namespace fivrs
