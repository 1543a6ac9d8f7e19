#pragma once
// Sample conversion for the DICOM decoder: stored values (any BitsAllocated/BitsStored/HighBit,
// signed or not) to the output scalar type, with the modality rescale applied, plus the in-plane
// resampling that corrects gantry tilt. Header-only templates, instantiated in PixelDecoder.cpp.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

namespace fivrs::dicom {

// How to read one stored sample (PS3.5 8.1.1): the BitsStored bits ending at HighBit of a
// BitsAllocated-wide little/native-endian word, two's complement when PixelRepresentation is 1.
struct SampleLayout {
  int bitsAllocated = 16;
  int bitsStored = 16;
  int highBit = 15;
  bool isSigned = false;
  double slope = 1;
  double intercept = 0;

  bool plain() const { return bitsStored == bitsAllocated && highBit == bitsStored - 1; }
  bool identity() const { return slope == 1 && intercept == 0; }
  double storedMin() const { return isSigned ? -std::ldexp(1.0, bitsStored - 1) : 0.0; }
  double storedMax() const {
    return isSigned ? std::ldexp(1.0, bitsStored - 1) - 1 : std::ldexp(1.0, bitsStored) - 1;
  }
};

template <typename Word> inline int64_t storedValue(Word raw, const SampleLayout& l) {
  using U = std::make_unsigned_t<Word>;
  uint64_t v = static_cast<U>(raw);
  v >>= (l.highBit + 1 - l.bitsStored);
  const uint64_t mask = l.bitsStored >= 64 ? ~0ull : ((1ull << l.bitsStored) - 1);
  v &= mask;
  if (l.isSigned && (v >> (l.bitsStored - 1)) & 1u) return static_cast<int64_t>(v) - (int64_t(1) << l.bitsStored);
  return static_cast<int64_t>(v);
}

template <typename Out> inline Out clampTo(double v) {
  if constexpr (std::is_floating_point_v<Out>) {
    return static_cast<Out>(v);
  } else {
    v = std::round(v);
    v = std::min(v, static_cast<double>(std::numeric_limits<Out>::max()));
    v = std::max(v, static_cast<double>(std::numeric_limits<Out>::lowest()));
    return static_cast<Out>(v);
  }
}

// Converts n stored samples (native byte order, `Word` = the BitsAllocated word) into `out`.
// Returns how many results had to be clamped to Out's range (0 for float outputs).
template <typename Word, typename Out>
std::size_t convertSamples(const void* in, std::size_t n, const SampleLayout& l, Out* out) {
  const Word* src = static_cast<const Word*>(in);
  if (l.plain() && l.identity()) {
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<Out>(src[i]);
    return 0;
  }
  std::size_t clamped = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int64_t s = l.plain() ? static_cast<int64_t>(src[i]) : storedValue(src[i], l);
    const double v = l.identity() ? static_cast<double>(s) : static_cast<double>(s) * l.slope + l.intercept;
    if constexpr (!std::is_floating_point_v<Out>)
      clamped += (v < static_cast<double>(std::numeric_limits<Out>::lowest()) ||
                  v > static_cast<double>(std::numeric_limits<Out>::max()));
    out[i] = clampTo<Out>(v);
  }
  return clamped;
}

// Dispatches on the stored word type (signedness matters for plain samples).
template <typename Out>
std::size_t convertFrame(const void* in, std::size_t n, const SampleLayout& l, Out* out) {
  switch (l.bitsAllocated) {
    case 8:
      return l.isSigned ? convertSamples<int8_t>(in, n, l, out) : convertSamples<uint8_t>(in, n, l, out);
    case 16:
      return l.isSigned ? convertSamples<int16_t>(in, n, l, out) : convertSamples<uint16_t>(in, n, l, out);
    default:
      return l.isSigned ? convertSamples<int32_t>(in, n, l, out) : convertSamples<uint32_t>(in, n, l, out);
  }
}

// Resamples one slice in place: new(i, j) = old(i + di, j + dj), bilinear; samples outside the
// stored image become `fill`. Used to undo gantry-tilt shear.
template <typename T>
void shiftSlice(T* slice, int cols, int rows, double di, double dj, double fill, std::vector<double>* scratch) {
  scratch->assign(slice, slice + static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
  const std::vector<double>& s = *scratch;
  auto at = [&](int i, int j) -> double {
    if (i < 0 || j < 0 || i >= cols || j >= rows) return fill;
    return s[static_cast<std::size_t>(j) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(i)];
  };
  for (int j = 0; j < rows; ++j) {
    const double y = j + dj;
    const int j0 = static_cast<int>(std::floor(y));
    const double fy = y - j0;
    for (int i = 0; i < cols; ++i) {
      const double x = i + di;
      const int i0 = static_cast<int>(std::floor(x));
      const double fx = x - i0;
      const double v = (at(i0, j0) * (1 - fx) + at(i0 + 1, j0) * fx) * (1 - fy) +
                       (at(i0, j0 + 1) * (1 - fx) + at(i0 + 1, j0 + 1) * fx) * fy;
      slice[static_cast<std::size_t>(j) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(i)] = clampTo<T>(v);
    }
  }
}

}  // namespace fivrs::dicom
