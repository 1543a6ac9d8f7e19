#include "Lz4Filter.h"

#include <hdf5.h>
#include <lz4.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "ChunkCodecs.h"

namespace fivrs::recording {
namespace {

std::uint64_t getBigEndian(const unsigned char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

// Decoding: the header's original size and block size, then each block (stored as it is when its
// compressed size equals its size). Anything inconsistent fails the read (0), as the plugin does.
std::size_t decode(std::size_t nbytes, std::size_t* bufSize, void** buf) {
  const auto* in = static_cast<const unsigned char*>(*buf);
  if (nbytes < 12) return 0;
  const std::uint64_t original = getBigEndian(in, 8);
  std::uint64_t blockSize = getBigEndian(in + 8, 4);
  // LZ4 expands at most ~255:1, so a larger claim is a damaged chunk (and no huge allocation).
  if (original > 255 * std::uint64_t(nbytes) + 64 || (original > 0 && blockSize == 0)) return 0;
  if (blockSize > original) blockSize = original;
  auto* out = static_cast<unsigned char*>(H5allocate_memory(std::size_t(original ? original : 1), false));
  if (!out) return 0;
  std::size_t at = 12;
  for (std::uint64_t done = 0; done < original;) {
    const std::uint64_t block = std::min(blockSize, original - done);
    if (at + 4 > nbytes) return H5free_memory(out), 0;
    const std::uint64_t packed = getBigEndian(in + at, 4);
    at += 4;
    if (packed > nbytes - at) return H5free_memory(out), 0;
    if (packed == block) {
      std::memcpy(out + done, in + at, std::size_t(block));
    } else {
      const int made = LZ4_decompress_safe(reinterpret_cast<const char*>(in + at), reinterpret_cast<char*>(out + done),
                                           static_cast<int>(packed), static_cast<int>(block));
      if (made < 0 || std::uint64_t(made) != block) return H5free_memory(out), 0;
    }
    at += std::size_t(packed);
    done += block;
  }
  H5free_memory(*buf);
  *buf = out;
  *bufSize = std::size_t(original ? original : 1);
  return std::size_t(original);
}

// Encoding (a dataset written through HDF5's pipeline): one block, as ChunkLz4 writes.
std::size_t encode(std::size_t nbytes, std::size_t* bufSize, void** buf) {
  ChunkLz4 codec;
  const ChunkCompressor::Chunk c = codec.compress(*buf, nbytes, 1);
  if (c.filterMask != 0) return 0;  // not smaller: HDF5 stores it unfiltered (the filter is optional)
  auto* out = static_cast<unsigned char*>(H5allocate_memory(c.bytes, false));
  if (!out) return 0;
  std::memcpy(out, c.data, c.bytes);
  H5free_memory(*buf);
  *buf = out;
  *bufSize = c.bytes;
  return c.bytes;
}

size_t lz4Filter(unsigned int flags, size_t, const unsigned int[], size_t nbytes, size_t* bufSize, void** buf) {
  return (flags & H5Z_FLAG_REVERSE) ? decode(nbytes, bufSize, buf) : encode(nbytes, bufSize, buf);
}

}  // namespace

bool registerLz4Filter() {
  static const bool registered = [] {
    // The name goes into the datasets' filter pipeline, where readers (h5dump) show it: it says
    // where the filter comes from.
    static const H5Z_class2_t filterClass = {H5Z_CLASS_T_VERS, ChunkLz4::kFilterId, 1, 1,
                                             "HDF5 lz4 filter; see https://github.com/HDFGroup/hdf5_plugins",
                                             nullptr, nullptr, lz4Filter};
    return H5Zregister(&filterClass) >= 0;
  }();
  return registered;
}

}  // namespace fivrs::recording
