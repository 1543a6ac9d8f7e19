#include "NrrdCompression.h"

#include <bzlib.h>
#include <libdeflate.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

namespace fivrs {

namespace {
// zlib and bzip2 count in unsigned int: feed them at most this much per call.
constexpr std::size_t kMaxStep = 1u << 30;

// A gzip member (1f 8b) or a zlib stream (its header check bits).
bool gzipOrZlibStart(const std::uint8_t* p, std::size_t n) {
  if (n < 2) return false;
  if (p[0] == 0x1f && p[1] == 0x8b) return true;
  return (p[0] & 0x0f) == 8 && ((p[0] << 8) | p[1]) % 31 == 0;
}
}  // namespace

struct StreamInflater::State {
  z_stream z{};
  bz_stream bz{};
  bool open = false;
};

StreamInflater::StreamInflater(Kind kind) : kind_(kind), state_(std::make_unique<State>()) { restart(); }

StreamInflater::~StreamInflater() {
  if (!state_->open) return;
  if (kind_ == Kind::Gzip) inflateEnd(&state_->z);
  else BZ2_bzDecompressEnd(&state_->bz);
}

bool StreamInflater::restart() {
  if (kind_ == Kind::Gzip) {
    if (state_->open) return inflateReset(&state_->z) == Z_OK;
    // 15 + 32: accept both gzip and zlib wrappers (teem writes gzip, some tools zlib).
    state_->open = inflateInit2(&state_->z, 15 + 32) == Z_OK;
  } else {
    if (state_->open) BZ2_bzDecompressEnd(&state_->bz);
    state_->bz = bz_stream{};
    state_->open = BZ2_bzDecompressInit(&state_->bz, 0, 0) == BZ_OK;
  }
  if (!state_->open) error_ = std::string("cannot initialise the ") + name() + " decoder (out of memory?)";
  return state_->open;
}

StreamInflater::Status StreamInflater::run(const std::uint8_t*& in, std::size_t& inLen, std::uint8_t*& out,
                                           std::size_t& outLen) {
  if (!state_->open) return Status::Error;
  const auto inStep = static_cast<unsigned>(std::min(inLen, kMaxStep));
  const auto outStep = static_cast<unsigned>(std::min(outLen, kMaxStep));
  unsigned inLeft = 0, outLeft = 0;
  Status status = Status::Ok;
  if (kind_ == Kind::Gzip) {
    z_stream& z = state_->z;
    z.next_in = const_cast<Bytef*>(in);  // zlib's API is not const-correct; it does not write
    z.avail_in = inStep;
    z.next_out = out;
    z.avail_out = outStep;
    const int rc = inflate(&z, Z_NO_FLUSH);
    inLeft = z.avail_in;
    outLeft = z.avail_out;
    if (rc == Z_STREAM_END) status = Status::End;
    else if (rc != Z_OK && rc != Z_BUF_ERROR) {  // Z_BUF_ERROR: no progress possible, not fatal
      error_ = std::string("corrupt (") + (z.msg ? z.msg : "zlib error " + std::to_string(rc)) + ")";
      status = Status::Error;
    }
  } else {
    bz_stream& b = state_->bz;
    b.next_in = reinterpret_cast<char*>(const_cast<std::uint8_t*>(in));
    b.avail_in = inStep;
    b.next_out = reinterpret_cast<char*>(out);
    b.avail_out = outStep;
    const int rc = BZ2_bzDecompress(&b);
    inLeft = b.avail_in;
    outLeft = b.avail_out;
    if (rc == BZ_STREAM_END) status = Status::End;
    else if (rc != BZ_OK) {
      error_ = "corrupt (bzip2 error " + std::to_string(rc) + ")";
      status = Status::Error;
    }
  }
  const std::size_t consumed = inStep - inLeft;
  const std::size_t produced = outStep - outLeft;
  in += consumed;
  inLen -= consumed;
  out += produced;
  outLen -= produced;
  return status;
}

bool StreamInflater::looksLikeMemberStart(const std::uint8_t* p, std::size_t n) const {
  if (kind_ == Kind::Bzip2) return n >= 3 && std::memcmp(p, "BZh", 3) == 0;
  return gzipOrZlibStart(p, n);
}

bool inflateWhole(const std::uint8_t* in, std::size_t inLen, std::uint8_t* out, std::size_t outLen) {
  const std::unique_ptr<libdeflate_decompressor, void (*)(libdeflate_decompressor*)> d(
      libdeflate_alloc_decompressor(), &libdeflate_free_decompressor);
  if (!d) return false;
  std::size_t done = 0;
  while (gzipOrZlibStart(in, inLen)) {
    if (done == outLen) return false;  // another member after the declared size: let zlib judge
    std::size_t consumed = 0, produced = 0;
    const bool gzip = in[0] == 0x1f && in[1] == 0x8b;
    const libdeflate_result rc =
        gzip ? libdeflate_gzip_decompress_ex(d.get(), in, inLen, out + done, outLen - done, &consumed, &produced)
             : libdeflate_zlib_decompress_ex(d.get(), in, inLen, out + done, outLen - done, &consumed, &produced);
    if (rc != LIBDEFLATE_SUCCESS || consumed == 0) return false;
    in += consumed;
    inLen -= consumed;
    done += produced;
  }
  return done == outLen;
}

struct GzipFileWriter::State {
  z_stream z{};
  bool open = false;
  std::vector<unsigned char> out = std::vector<unsigned char>(1u << 18);
};

GzipFileWriter::GzipFileWriter(std::FILE* file, int level) : file_(file), state_(std::make_unique<State>()) {
  // 15 + 16: gzip wrapper, as teem writes it.
  state_->open = deflateInit2(&state_->z, level, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) == Z_OK;
  if (!state_->open) error_ = "cannot initialise the gzip encoder (out of memory?)";
}

GzipFileWriter::~GzipFileWriter() {
  if (state_->open) deflateEnd(&state_->z);
}

bool GzipFileWriter::pump(int flush) {
  z_stream& z = state_->z;
  while (true) {
    z.next_out = state_->out.data();
    z.avail_out = static_cast<unsigned>(state_->out.size());
    const int rc = deflate(&z, flush);
    if (rc == Z_STREAM_ERROR) {
      error_ = "gzip compression failed";
      return false;
    }
    const std::size_t have = state_->out.size() - z.avail_out;
    if (have && std::fwrite(state_->out.data(), 1, have, file_) != have) {
      error_ = std::string("cannot write (") + std::strerror(errno) + "); check free disk space";
      return false;
    }
    if (flush == Z_FINISH ? rc == Z_STREAM_END : (z.avail_in == 0 && z.avail_out != 0)) return true;
  }
}

bool GzipFileWriter::write(const void* data, std::size_t size) {
  if (!state_->open) return false;
  const auto* p = static_cast<const unsigned char*>(data);
  while (size > 0) {
    const std::size_t step = std::min(size, kMaxStep);
    state_->z.next_in = const_cast<unsigned char*>(p);
    state_->z.avail_in = static_cast<unsigned>(step);
    if (!pump(Z_NO_FLUSH)) return false;
    p += step;
    size -= step;
  }
  return true;
}

bool GzipFileWriter::finish() {
  if (!state_->open) return false;
  state_->z.next_in = nullptr;
  state_->z.avail_in = 0;
  return pump(Z_FINISH);
}

}  // namespace fivrs
