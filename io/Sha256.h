#pragma once
#include <cstddef>
#include <string>

namespace fivrs {
// Lower-case hex SHA-256 of a byte range. OpenSSL's libcrypto (SHA-NI/AVX2 where the CPU has
// them): about 10x Qt's portable implementation, which made hashing the voxels most of
// `fivrs-cli info`'s time. No OpenSSL types leak out.
std::string sha256Hex(const void* data, std::size_t size);
}  // namespace fivrs
