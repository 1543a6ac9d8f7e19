#pragma once
// Internal to the NRRD payload reader: file access and the Output that decoders write into.
// Shared by NrrdDataReader.cpp (raw, gzip, bzip2) and NrrdTextDecoder.cpp (ascii, hex).
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "NrrdDataReader.h"

namespace fivrs {
namespace nrrdio {

constexpr std::size_t kChunk = 1u << 20;     // read/staging granularity (a multiple of every element size)
constexpr std::size_t kMaxWindow = 1u << 28;  // largest single fread/inflate target
// deflate cannot expand more than 1032:1 (zlib technical details); a gzip payload declared
// bigger than that is a lying header, whatever the stream says.
constexpr std::uint64_t kGzipMaxRatio = 1032;
// Whole-buffer inflate (libdeflate) holds the compressed part in memory beside the array: only
// for parts at most this fraction of their decoded size (labelmaps compress 50-500:1; a CT that
// compresses 3:1 streams through zlib and keeps the load's peak memory at the array's size).
constexpr std::uint64_t kWholeInflateMinRatio = 8;

struct File {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f{nullptr, &std::fclose};
  std::uint64_t size = 0;
  bool open(const std::string& path, std::string* why) {
    f.reset(std::fopen(path.c_str(), "rb"));
    struct stat st {};
    if (!f || fstat(fileno(f.get()), &st) != 0) {
      *why = "cannot open data file '" + path + "' (" + std::strerror(errno) + "); check the 'data file' field";
      return false;
    }
    size = static_cast<std::uint64_t>(st.st_size);
    return true;
  }
  bool seek(std::uint64_t pos) {
    return pos <= static_cast<std::uint64_t>(std::numeric_limits<off_t>::max()) &&
           fseeko(f.get(), static_cast<off_t>(pos), SEEK_SET) == 0;
  }
  // Seeks past a byte skip, explaining a skip that cannot be honoured.
  bool skipBytes(std::int64_t skip, std::string* why) {
    const std::uint64_t here = tell();
    if (skip < 0 || static_cast<std::uint64_t>(skip) > size - std::min(size, here) || !seek(here + static_cast<std::uint64_t>(skip))) {
      *why = "'byte skip: " + std::to_string(skip) + "' passes the end of the data; the file is truncated or the header is wrong";
      return false;
    }
    return true;
  }
  std::uint64_t tell() { return static_cast<std::uint64_t>(ftello(f.get())); }
};

inline std::string fileLabel(const NrrdPayloadPart& part, bool attached) {
  return attached ? std::string("the file") : "data file '" + std::filesystem::path(part.path).filename().string() + "'";
}

inline bool skipLines(File& file, std::int64_t lines, std::string* why) {
  for (std::int64_t n = 0; n < lines;) {
    const int c = std::fgetc(file.f.get());
    if (c == EOF) {
      *why = "'line skip: " + std::to_string(lines) + "' passes the end of the data; the file is truncated or the header is wrong";
      return false;
    }
    if (c == '\n') ++n;
  }
  return true;
}


}  // namespace nrrdio

// Where decoded bytes go: straight into the final buffer (no copy), or through one chunk to a
// sink. `ring` (compressed data with byte skip -1) keeps only the last bytes of a part.
class NrrdDataReader::Output {
 public:
  Output(std::uint8_t* buffer, std::uint64_t total, std::size_t elementSize, bool swap)
      : direct_(buffer), total_(total), elementSize_(elementSize), swap_(swap) {}
  Output(PayloadSink* sink, std::uint64_t total, std::size_t elementSize, bool swap)
      : sink_(sink), staging_(nrrdio::kChunk), total_(total), elementSize_(elementSize), swap_(swap) {}

  void beginPart(std::uint64_t bytes, bool ring) {
    partBytes_ = bytes;
    done_ = 0;
    ring_ = ring && direct_;
    ringPos_ = 0;
  }
  bool ring() const { return ring_; }
  std::uint64_t done() const { return done_; }  // bytes produced for this part (ring: may exceed)
  bool full() const { return !ring_ && done_ >= partBytes_; }

  std::uint8_t* window(std::size_t* len) {
    if (direct_) {
      const std::uint64_t at = ring_ ? ringPos_ : done_;
      *len = static_cast<std::size_t>(std::min<std::uint64_t>(partBytes_ - at, nrrdio::kMaxWindow));
      return direct_ + written_ + at;
    }
    *len = static_cast<std::size_t>(std::min<std::uint64_t>(staging_.size() - fill_, partBytes_ - done_));
    return staging_.data() + fill_;
  }
  // The whole of the current part as one buffer, where decoded bytes go straight into the final
  // array and nothing of the part is written yet; null otherwise (sink, ring, part under way).
  std::uint8_t* wholePart() { return direct_ && !ring_ && done_ == 0 ? direct_ + written_ : nullptr; }
  bool commit(std::size_t n) {
    done_ += n;
    if (direct_) {
      if (ring_) ringPos_ = (ringPos_ + n) % partBytes_;
      return true;
    }
    fill_ += n;
    return fill_ < staging_.size() || flush();
  }
  void endPart() {
    // Ring: the oldest kept byte is at ringPos_; rotate it to the front.
    if (ring_ && done_ > partBytes_)
      std::rotate(direct_ + written_, direct_ + written_ + ringPos_, direct_ + written_ + partBytes_);
    written_ += partBytes_;
  }
  bool finish() {
    if (!direct_) return flush();
    if (swap_) swapBytes(direct_, static_cast<std::size_t>(total_), elementSize_);
    return true;
  }
  void setSwap(bool swap) { swap_ = swap; }
  std::string sinkError() const { return sink_ ? sink_->error() : std::string(); }

 private:
  bool flush() {
    if (fill_ == 0) return true;
    if (swap_) swapBytes(staging_.data(), fill_, elementSize_);
    const bool ok = sink_->write(staging_.data(), fill_);
    fill_ = 0;
    return ok;
  }
  std::uint8_t* direct_ = nullptr;
  PayloadSink* sink_ = nullptr;
  std::vector<std::uint8_t> staging_;
  std::size_t fill_ = 0;
  std::uint64_t total_ = 0, written_ = 0, partBytes_ = 0, done_ = 0, ringPos_ = 0;
  std::size_t elementSize_ = 1;
  bool swap_ = false, ring_ = false;
};

}  // namespace fivrs
