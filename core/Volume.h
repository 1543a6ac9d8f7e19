#pragma once
// A scalar volume: a grid and its voxels (i fastest, native byte order).
#include <cstdint>
#include <string>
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

class Volume {
 public:
  Volume() = default;
  Volume(const ImageGeometry& geometry, ScalarType type);

  const ImageGeometry& geometry() const { return geometry_; }
  ImageGeometry& geometry() { return geometry_; }
  ScalarType scalarType() const { return type_; }
  std::size_t voxelCount() const { return geometry_.voxelCount(); }

  const std::vector<uint8_t>& bytes() const { return bytes_; }
  std::vector<uint8_t>& bytes() { return bytes_; }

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
  std::vector<uint8_t> bytes_;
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
