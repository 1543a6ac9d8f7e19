#pragma once
// [shuffle, deflate] chunks with libdeflate instead of zlib (ChunkCompressor.h). Measured on the
// recording cameras' 640x480 frames: libdeflate level 1 takes 4.4 ms per RGB image where zlib's
// level 1 takes 8.0, and makes it 7 % smaller (280 / 301 kB).
#include "ChunkCompressor.h"

struct libdeflate_compressor;

namespace fivrs::recording {

class ChunkDeflater : public ChunkCompressor {
 public:
  // level 1..12 (libdeflate's levels; 1 is the fastest).
  explicit ChunkDeflater(int level = 1);
  ~ChunkDeflater() override;
  ChunkDeflater(const ChunkDeflater&) = delete;
  ChunkDeflater& operator=(const ChunkDeflater&) = delete;

  Chunk compress(const void* data, std::size_t bytes, std::size_t elementSize) override;
  void declare(H5::DSetCreatPropList& create) const override;

 private:
  libdeflate_compressor* compressor_;
  int level_;
  std::vector<unsigned char> out_;
};

// [shuffle, lz4] chunks in the format of HDF5's registered LZ4 filter (32004): the original size
// (8 bytes, big-endian), the block size (4 bytes, big-endian), then per block its compressed
// size (4 bytes, big-endian) and the LZ4 block, or the block as it is when LZ4 did not make it
// smaller (its size then equals the block size). One block per chunk.
class ChunkLz4 : public ChunkCompressor {
 public:
  Chunk compress(const void* data, std::size_t bytes, std::size_t elementSize) override;
  void declare(H5::DSetCreatPropList& create) const override;

  static constexpr H5Z_filter_t kFilterId = 32004;

 private:
  std::vector<unsigned char> out_;
};

}  // namespace fivrs::recording
