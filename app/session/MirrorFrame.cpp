#include "MirrorFrame.h"

#include <QDateTime>

#include <cstring>

namespace fivrs::session {

namespace {

constexpr uint32_t kMagic = 0x524d5646;  // "FVMR"
constexpr uint32_t kVersion = 1;

struct Header {
  uint32_t magic = kMagic;
  uint32_t version = kVersion;
  uint64_t seq = 0;
  int32_t width = 0, height = 0;
  double timeS = 0;
  int64_t wallMs = 0;
};
static_assert(sizeof(Header) == 40);

}  // namespace

int mirrorSegmentBytes(int maxBytes) { return int(sizeof(Header)) + maxBytes; }

bool MirrorWriter::create(const QString& key, int maxBytes, QString* error) {
  close();
  memory_.setKey(key);
  // A segment of a session that crashed may still exist under this key: take it over.
  if (!memory_.create(mirrorSegmentBytes(maxBytes))) {
    if (memory_.error() != QSharedMemory::AlreadyExists || !memory_.attach() || memory_.size() < mirrorSegmentBytes(maxBytes)) {
      if (error) *error = QStringLiteral("cannot create the mirror's shared memory %1: %2").arg(key, memory_.errorString());
      memory_.detach();
      return false;
    }
  }
  capacity_ = maxBytes;
  memory_.lock();
  Header h;
  std::memcpy(memory_.data(), &h, sizeof h);
  memory_.unlock();
  return true;
}

bool MirrorWriter::write(int width, int height, const uchar* rgb, int bytesPerLine, double timeS) {
  const int row = width * 3;
  if (!active() || width <= 0 || height <= 0 || row * height > capacity_) return false;
  memory_.lock();
  auto* base = static_cast<char*>(memory_.data());
  for (int y = 0; y < height; ++y) std::memcpy(base + sizeof(Header) + std::size_t(y) * row, rgb + std::size_t(y) * bytesPerLine, row);
  Header h;
  h.seq = ++seq_;
  h.width = width;
  h.height = height;
  h.timeS = timeS;
  h.wallMs = QDateTime::currentMSecsSinceEpoch();
  std::memcpy(base, &h, sizeof h);
  memory_.unlock();
  return true;
}

void MirrorWriter::close() {
  if (memory_.isAttached()) memory_.detach();
  seq_ = 0;
  capacity_ = 0;
}

bool MirrorReader::attach(const QString& key, QString* error) {
  if (memory_.isAttached()) memory_.detach();
  memory_.setKey(key);
  if (!memory_.attach(QSharedMemory::ReadOnly)) {
    if (error) *error = QStringLiteral("cannot attach to the mirror's shared memory %1: %2").arg(key, memory_.errorString());
    return false;
  }
  return true;
}

bool MirrorReader::read(MirrorImage* out) {
  if (!memory_.isAttached() || memory_.size() < int(sizeof(Header))) return false;
  memory_.lock();
  Header h;
  const auto* base = static_cast<const char*>(memory_.constData());
  std::memcpy(&h, base, sizeof h);
  const qint64 bytes = qint64(h.width) * h.height * 3;
  const bool ok = h.magic == kMagic && h.version == kVersion && h.seq > 0 && h.width > 0 && h.height > 0 &&
                  bytes <= memory_.size() - qint64(sizeof(Header));
  if (ok) {
    out->width = h.width;
    out->height = h.height;
    out->seq = h.seq;
    out->timeS = h.timeS;
    out->wallMs = h.wallMs;
    out->rgb = QByteArray(base + sizeof(Header), int(bytes));
  }
  memory_.unlock();
  return ok;
}

}  // namespace fivrs::session
