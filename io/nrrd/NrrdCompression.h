#pragma once
// gzip/zlib and bzip2 (de)compression for NRRD payloads: decoders write straight into the
// caller's buffer and the gzip writer compresses as bytes arrive, so no whole-array copy of the
// uncompressed data is ever held. Streaming through zlib/bzip2, or for gzip payloads that are
// small next to their decoded size, whole-buffer through libdeflate.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

namespace fivrs {

class StreamInflater {
 public:
  enum class Kind { Gzip, Bzip2 };
  enum class Status { Ok, End, Error };

  explicit StreamInflater(Kind kind);
  ~StreamInflater();
  StreamInflater(const StreamInflater&) = delete;
  StreamInflater& operator=(const StreamInflater&) = delete;

  // Decompresses from [in, in + inLen) into [out, out + outLen), advancing both by what was
  // consumed and produced. End: the current stream (gzip member) is complete.
  Status run(const std::uint8_t*& in, std::size_t& inLen, std::uint8_t*& out, std::size_t& outLen);
  // After End: starts the next concatenated member (gzip/bzip2 allow several in one file).
  bool restart();
  // Whether `p` starts a new member of this kind (gzip 1f 8b, zlib header, bzip2 "BZh").
  bool looksLikeMemberStart(const std::uint8_t* p, std::size_t n) const;
  const std::string& error() const { return error_; }
  const char* name() const { return kind_ == Kind::Gzip ? "gzip" : "bzip2"; }

 private:
  struct State;
  Kind kind_;
  std::unique_ptr<State> state_;
  std::string error_;
};

// Inflates a whole gzip (or zlib) payload with libdeflate, 2-3x faster than zlib's streaming
// inflate but only on whole buffers: all input at once, straight into a buffer of exactly the
// decoded size. Concatenated members (pigz, cat a.gz b.gz) fill the buffer one after the other.
// True only when the members fill [out, out + outLen) exactly and what follows them starts no
// further member (other trailing bytes are ignored, as teem does). False on anything else
// (corrupt, truncated, longer or shorter than outLen): the buffer then holds garbage and the
// caller decodes again with StreamInflater, whose error says what is wrong.
bool inflateWhole(const std::uint8_t* in, std::size_t inLen, std::uint8_t* out, std::size_t outLen);

// gzip-compresses into an open file as data arrives (a gzip member, readable by teem, ITK,
// 3D Slicer, pynrrd and gunzip).
class GzipFileWriter {
 public:
  GzipFileWriter(std::FILE* file, int level);
  ~GzipFileWriter();
  GzipFileWriter(const GzipFileWriter&) = delete;
  GzipFileWriter& operator=(const GzipFileWriter&) = delete;

  bool write(const void* data, std::size_t size);
  bool finish();
  const std::string& error() const { return error_; }

 private:
  bool pump(int flush);
  struct State;
  std::FILE* file_;
  std::unique_ptr<State> state_;
  std::string error_;
};

}  // namespace fivrs
