#include "Sha256.h"

#include <QCryptographicHash>

namespace fivrs {

std::string sha256Hex(const void* data, std::size_t size) {
  QCryptographicHash hash(QCryptographicHash::Sha256);
  // addData takes at most a qsizetype-sized view; feed large volumes in chunks.
  const char* p = static_cast<const char*>(data);
  constexpr std::size_t kChunk = std::size_t(1) << 30;
  while (size > 0) {
    const std::size_t n = size < kChunk ? size : kChunk;
    hash.addData(QByteArrayView(p, static_cast<qsizetype>(n)));
    p += n;
    size -= n;
  }
  return hash.result().toHex().toStdString();
}

}  // namespace fivrs
