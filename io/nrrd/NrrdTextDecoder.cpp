// ASCII and hex NRRD payloads: numbers or hex digits read in chunks and stored as the array's
// type, with errors for values that do not fit and for too few or too many values.
#include <cctype>
#include <cmath>
#include <cstring>

#include "NrrdPayloadIo.h"

namespace fivrs {

namespace {

// Value of a text token as the array's type; false when it does not fit (e.g. 300 in uchar).
bool storeValue(double v, ScalarType t, std::uint8_t* dst) {
  auto store = [&](auto lo, auto hi, auto tag) {
    using T = decltype(tag);
    if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)) || v != std::trunc(v)) return false;
    const T x = static_cast<T>(v);
    std::memcpy(dst, &x, sizeof x);
    return true;
  };
  switch (t) {
    case ScalarType::UInt8: return store(0, 255, std::uint8_t{});
    case ScalarType::Int8: return store(-128, 127, std::int8_t{});
    case ScalarType::UInt16: return store(0, 65535, std::uint16_t{});
    case ScalarType::Int16: return store(-32768, 32767, std::int16_t{});
    case ScalarType::UInt32: return store(0u, 4294967295u, std::uint32_t{});
    case ScalarType::Int32: return store(-2147483648.0, 2147483647.0, std::int32_t{});
    case ScalarType::Float32: {
      const float x = static_cast<float>(v);
      std::memcpy(dst, &x, sizeof x);
      return true;
    }
    case ScalarType::Float64: std::memcpy(dst, &v, sizeof v); return true;
  }
  return false;
}


}  // namespace

using nrrdio::File;
using nrrdio::fileLabel;
using nrrdio::kChunk;
using nrrdio::skipLines;

bool NrrdDataReader::readTextPart(const NrrdPayloadPart& part, Output& out, std::string* why) {
  File file;
  if (!file.open(part.path, why) || !file.seek(part.offset) || !skipLines(file, info_.lineSkip, why) ||
      !file.skipBytes(info_.byteSkip, why)) {
    if (why->empty()) *why = "the data starts past the end of the file; the file is truncated";
    return false;
  }
  const bool attached = info_.dataFiles.empty();
  const bool hex = info_.encoding == NrrdEncoding::Hex;
  const std::size_t es = info_.elementSize();
  const std::string label = fileLabel(part, attached);
  std::uint8_t value[8];
  std::size_t valueFill = 0;
  auto emit = [&](const std::uint8_t* bytes, std::size_t n) {
    while (n > 0) {
      if (out.full()) {
        *why = label + " holds more " + (hex ? "hex digits" : "numbers") + " than the header declares (" +
               describeDeclaredArray(info_) + "); fix sizes or type";
        return false;
      }
      std::size_t len = 0;
      std::uint8_t* w = out.window(&len);
      len = std::min(len, n);
      std::memcpy(w, bytes, len);
      if (!out.commit(len)) return false;
      bytes += len;
      n -= len;
    }
    return true;
  };
  std::vector<char> buf(kChunk);
  std::string token;
  int nibble = -1;
  auto endToken = [&]() {
    if (token.empty()) return true;
    double v = 0;
    if (!parseDouble(token, &v) || !storeValue(v, info_.type, value)) {
      *why = label + ": '" + token.substr(0, 40) + "' (value " + std::to_string(out.done() / es + 1) +
             ") is not a number that fits " + scalarTypeName(info_.type);
      return false;
    }
    token.clear();
    return emit(value, es);
  };
  while (true) {
    const std::size_t n = std::fread(buf.data(), 1, buf.size(), file.f.get());
    for (std::size_t i = 0; i < n; ++i) {
      const char c = buf[i];
      const bool space = std::isspace(static_cast<unsigned char>(c)) != 0;
      if (hex) {
        if (space) continue;
        const int d = std::isdigit(static_cast<unsigned char>(c)) ? c - '0'
                      : (c >= 'a' && c <= 'f') ? c - 'a' + 10 : (c >= 'A' && c <= 'F') ? c - 'A' + 10 : -1;
        if (d < 0) {
          *why = label + ": '" + std::string(1, c) + "' is not a hex digit; the data is damaged";
          return false;
        }
        if (nibble < 0) {
          nibble = d;
        } else {
          value[valueFill++] = static_cast<std::uint8_t>(nibble * 16 + d);
          nibble = -1;
          if (valueFill == sizeof value) {
            if (!emit(value, valueFill)) return false;
            valueFill = 0;
          }
        }
      } else if (space || c == ',') {
        if (!endToken()) return false;
      } else if (token.size() < 64) {
        token.push_back(c);
      } else {
        *why = label + ": a value longer than 64 characters; this is not ASCII NRRD data";
        return false;
      }
    }
    if (n < buf.size()) break;
  }
  if ((hex && !emit(value, valueFill)) || (!hex && !endToken())) return false;
  if (out.done() < part.bytes) {
    *why = label + " ends after " + std::to_string(out.done() / es) + " of the " + std::to_string(part.bytes / es) +
           " values the header declares (" + describeDeclaredArray(info_) + "), the file is truncated or the header is wrong";
    return false;
  }
  return true;
}

}  // namespace fivrs
