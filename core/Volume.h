#pragma once
// A scalar volume: a grid and its voxels (i fastest, native byte order).
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "ImageGeometry.h"

namespace fivrs {

enum class ScalarType { UInt8, Int8, UInt16, Int16, UInt32, Int32, Float32, Float64 };

std::size_t scalarSize(ScalarType t);
// The INTERFACES.md spelling: "uint8", "int16", "float32"...
const char* scalarTypeName(ScalarType t);

template <typename T> constexpr ScalarType scalarTypeOf();
template <> constexpr ScalarType scalarTypeOf<uint8_t>() { return ScalarType::UInt8; }
template <> constexpr ScalarType scalarTypeOf<int8_t>() { return ScalarType::Int8; }
template <> constexpr ScalarType scalarTypeOf<uint16_t>() { return ScalarType::UInt16; }
template <> constexpr ScalarType scalarTypeOf<int16_t>() { return ScalarType::Int16; }
template <> constexpr ScalarType scalarTypeOf<uint32_t>() { return ScalarType::UInt32; }
template <> constexpr ScalarType scalarTypeOf<int32_t>() { return ScalarType::Int32; }
template <> constexpr ScalarType scalarTypeOf<float>() { return ScalarType::Float32; }
template <> constexpr ScalarType scalarTypeOf<double>() { return ScalarType::Float64; }

// Allocates with calloc and leaves value-initialised elements alone: memory comes zeroed from
// calloc, and for large blocks (fresh pages from the kernel) calloc does not write it, so a
// 134 MB volume costs no zero-fill pass; its pages are mapped when first written, typically by
// the reader filling it. Elements constructed with a value are written as usual.
template <typename T> struct ZeroedAllocator {
  using value_type = T;
  ZeroedAllocator() = default;
  template <typename U> ZeroedAllocator(const ZeroedAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n == 0) n = 1;
    if (void* p = std::calloc(n, sizeof(T))) return static_cast<T*>(p);
    throw std::bad_alloc();
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }
  template <typename U> void construct(U*) noexcept {  // already zero (see VoxelBytes::resize)
    static_assert(std::is_trivially_default_constructible_v<U>, "ZeroedAllocator is for plain numbers");
  }
  template <typename U, typename... Args> void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <typename U> bool operator==(const ZeroedAllocator<U>&) const noexcept { return true; }
  template <typename U> bool operator!=(const ZeroedAllocator<U>&) const noexcept { return false; }
};

// A volume's bytes: a std::vector that is zero-initialised for free (ZeroedAllocator). It converts
// to and compares with std::vector<uint8_t>, so code written for that type keeps working.
class VoxelBytes : public std::vector<uint8_t, ZeroedAllocator<uint8_t>> {
 public:
  using Base = std::vector<uint8_t, ZeroedAllocator<uint8_t>>;
  using Base::Base;
  VoxelBytes() = default;
  VoxelBytes& operator=(const std::vector<uint8_t>& v) {
    assign(v.begin(), v.end());
    return *this;
  }
  operator std::vector<uint8_t>() const { return std::vector<uint8_t>(begin(), end()); }
  // Growing zero-fills the new bytes (in reused capacity they would keep old values).
  void resize(size_type n) {
    const size_type old = size();
    const bool fresh = n > capacity();
    Base::resize(n);
    if (!fresh && n > old) std::fill(data() + old, data() + n, uint8_t(0));
  }
  void resize(size_type n, uint8_t value) { Base::resize(n, value); }
};
inline bool operator==(const VoxelBytes& a, const VoxelBytes& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
}
inline bool operator!=(const VoxelBytes& a, const VoxelBytes& b) { return !(a == b); }
inline bool operator==(const VoxelBytes& a, const std::vector<uint8_t>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
}
inline bool operator==(const std::vector<uint8_t>& a, const VoxelBytes& b) { return b == a; }
inline bool operator!=(const VoxelBytes& a, const std::vector<uint8_t>& b) { return !(a == b); }
inline bool operator!=(const std::vector<uint8_t>& a, const VoxelBytes& b) { return !(b == a); }

class Volume {
 public:
  Volume() = default;
  // Voxels start at zero (without a zero-fill pass, see ZeroedAllocator).
  Volume(const ImageGeometry& geometry, ScalarType type);

  const ImageGeometry& geometry() const { return geometry_; }
  ImageGeometry& geometry() { return geometry_; }
  ScalarType scalarType() const { return type_; }
  std::size_t voxelCount() const { return geometry_.voxelCount(); }

  const VoxelBytes& bytes() const { return bytes_; }
  VoxelBytes& bytes() { return bytes_; }

  template <typename T> T* data() {
    return type_ == scalarTypeOf<T>() ? reinterpret_cast<T*>(bytes_.data()) : nullptr;
  }
  template <typename T> const T* data() const {
    return type_ == scalarTypeOf<T>() ? reinterpret_cast<const T*>(bytes_.data()) : nullptr;
  }

  // Voxel value as double, whatever the scalar type. Index must be inside the grid.
  double valueAt(std::size_t linearIndex) const;
  double valueAt(int i, int j, int k) const { return valueAt(geometry_.linearIndex(i, j, k)); }

  // Minimum and maximum voxel value (0, 0 for an empty volume).
  std::pair<double, double> range() const;

 private:
  ImageGeometry geometry_;
  ScalarType type_ = ScalarType::UInt8;
  VoxelBytes bytes_;
};

// Calls f(const T* voxels) with the volume's voxels cast to their real type.
template <typename F> decltype(auto) dispatchScalars(const Volume& v, F&& f) {
  switch (v.scalarType()) {
    case ScalarType::UInt8: return f(v.data<uint8_t>());
    case ScalarType::Int8: return f(v.data<int8_t>());
    case ScalarType::UInt16: return f(v.data<uint16_t>());
    case ScalarType::Int16: return f(v.data<int16_t>());
    case ScalarType::UInt32: return f(v.data<uint32_t>());
    case ScalarType::Int32: return f(v.data<int32_t>());
    case ScalarType::Float32: return f(v.data<float>());
    case ScalarType::Float64: break;
  }
  return f(v.data<double>());
}

}  // namespace fivrs
