#include "ChunkDeflater.h"

#include <libdeflate.h>

#include <algorithm>
#include <new>

namespace fivrs::recording {

ChunkDeflater::ChunkDeflater(int level) : compressor_(libdeflate_alloc_compressor(std::clamp(level, 1, 12))) {
  if (!compressor_) throw std::bad_alloc();
}

ChunkDeflater::~ChunkDeflater() { libdeflate_free_compressor(compressor_); }

ChunkDeflater::Chunk ChunkDeflater::compress(const void* data, std::size_t bytes, std::size_t elementSize) {
  const auto* in = static_cast<const unsigned char*>(data);
  // HDF5's shuffle: byte b of every element, for b = 0..size-1; a tail shorter than an element
  // stays as it is. One-byte elements are left alone (the filter does the same).
  if (elementSize > 1) {
    shuffled_.resize(bytes);
    const std::size_t n = bytes / elementSize;
    unsigned char* out = shuffled_.data();
    if (elementSize == 4) {  // depth images: one pass
      for (std::size_t i = 0; i < n; ++i) {
        const unsigned char* e = in + 4 * i;
        out[i] = e[0];
        out[n + i] = e[1];
        out[2 * n + i] = e[2];
        out[3 * n + i] = e[3];
      }
    } else {
      for (std::size_t b = 0; b < elementSize; ++b)
        for (std::size_t i = 0; i < n; ++i) out[b * n + i] = in[i * elementSize + b];
    }
    std::copy(in + n * elementSize, in + bytes, shuffled_.data() + n * elementSize);
    in = shuffled_.data();
  }
  out_.resize(std::max<std::size_t>(libdeflate_zlib_compress_bound(compressor_, bytes), 64));
  const std::size_t packed = libdeflate_zlib_compress(compressor_, in, bytes, out_.data(), out_.size());
  if (packed == 0 || packed >= bytes) return {data, bytes, 0x3u};
  return {out_.data(), packed, 0u};
}

}  // namespace fivrs::recording
