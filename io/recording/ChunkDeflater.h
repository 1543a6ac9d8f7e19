#pragma once
// Compresses one chunk the way a dataset's shuffle + deflate pipeline would (byte shuffle of
// `elementSize`-byte elements, then a zlib stream), with libdeflate instead of zlib, for
// H5Dwrite_chunk: readers decode it with HDF5's own filters (h5py included). Measured on the
// recording cameras' 640x480 frames (fivrs-bench record_cpu_share_10hz): libdeflate level 1 takes
// 4.4 ms per RGB image where zlib's level 1 takes 8.0, and makes it 7 % smaller (280 / 301 kB).
#include <cstddef>
#include <cstdint>
#include <vector>

struct libdeflate_compressor;

namespace fivrs::recording {

class ChunkDeflater {
 public:
  // level 1..12 (libdeflate's levels; 1 is the fastest).
  explicit ChunkDeflater(int level);
  ~ChunkDeflater();
  ChunkDeflater(const ChunkDeflater&) = delete;
  ChunkDeflater& operator=(const ChunkDeflater&) = delete;

  struct Chunk {
    const void* data;
    std::size_t bytes;
    // H5Dwrite_chunk's filter mask for a pipeline of [shuffle, deflate]: 0 when both were
    // applied; both bits set when the data did not get smaller and is stored as it is (both
    // filters are optional, so readers then skip them).
    std::uint32_t filterMask;
  };
  // The chunk to store for `bytes` of data; valid until the next call.
  Chunk compress(const void* data, std::size_t bytes, std::size_t elementSize);

 private:
  libdeflate_compressor* compressor_;
  std::vector<unsigned char> shuffled_, out_;
};

}  // namespace fivrs::recording
