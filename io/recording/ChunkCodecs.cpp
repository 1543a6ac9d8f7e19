#include "ChunkCodecs.h"

#include <libdeflate.h>
#include <lz4.h>

#include <algorithm>
#include <new>

namespace fivrs::recording {
namespace {
constexpr std::uint32_t kStoredAsIs = 0x3u;  // both filters of the two-filter pipeline skipped

void putBigEndian(unsigned char* p, std::uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i, v >>= 8) p[i] = static_cast<unsigned char>(v & 0xff);
}
}  // namespace

ChunkDeflater::ChunkDeflater(int level)
    : compressor_(libdeflate_alloc_compressor(std::clamp(level, 1, 12))), level_(std::clamp(level, 1, 12)) {
  if (!compressor_) throw std::bad_alloc();
}

ChunkDeflater::~ChunkDeflater() { libdeflate_free_compressor(compressor_); }

ChunkCompressor::Chunk ChunkDeflater::compress(const void* data, std::size_t bytes, std::size_t elementSize) {
  const unsigned char* in = shuffle(data, bytes, elementSize);
  out_.resize(std::max<std::size_t>(libdeflate_zlib_compress_bound(compressor_, bytes), 64));
  const std::size_t packed = libdeflate_zlib_compress(compressor_, in, bytes, out_.data(), out_.size());
  if (packed == 0 || packed >= bytes) return {data, bytes, kStoredAsIs};
  return {out_.data(), packed, 0u};
}

void ChunkDeflater::declare(H5::DSetCreatPropList& create) const {
  create.setShuffle();
  create.setDeflate(std::min(level_, 9));  // the level is only a note for readers
}

ChunkCompressor::Chunk ChunkLz4::compress(const void* data, std::size_t bytes, std::size_t elementSize) {
  if (bytes == 0 || bytes > std::size_t(LZ4_MAX_INPUT_SIZE)) return {data, bytes, kStoredAsIs};
  const unsigned char* in = shuffle(data, bytes, elementSize);
  const int bound = LZ4_compressBound(static_cast<int>(bytes));
  out_.resize(16 + std::size_t(bound));
  putBigEndian(out_.data(), bytes, 8);
  putBigEndian(out_.data() + 8, bytes, 4);  // one block: the block size is the chunk's
  const int packed = LZ4_compress_default(reinterpret_cast<const char*>(in), reinterpret_cast<char*>(out_.data() + 16),
                                          static_cast<int>(bytes), bound);
  if (packed <= 0 || std::size_t(packed) + 16 >= bytes) return {data, bytes, kStoredAsIs};
  putBigEndian(out_.data() + 12, std::uint64_t(packed), 4);
  return {out_.data(), 16 + std::size_t(packed), 0u};
}

void ChunkLz4::declare(H5::DSetCreatPropList& create) const {
  create.setShuffle();
  // Optional: HDF5 then makes the dataset even where the filter is not installed (the recorder
  // never needs it: it writes the chunks itself); readers without it get a clear HDF5 error.
  // No parameters: the filter's default block size (1 GB), so one block per chunk as written here.
  create.setFilter(kFilterId, H5Z_FLAG_OPTIONAL, 0, nullptr);
}

}  // namespace fivrs::recording
