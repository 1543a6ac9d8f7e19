#include "Volume.h"

#include <algorithm>

namespace fivrs {

std::size_t scalarSize(ScalarType t) {
  switch (t) {
    case ScalarType::UInt8:
    case ScalarType::Int8: return 1;
    case ScalarType::UInt16:
    case ScalarType::Int16: return 2;
    case ScalarType::UInt32:
    case ScalarType::Int32:
    case ScalarType::Float32: return 4;
    case ScalarType::Float64: return 8;
  }
  return 1;
}

const char* scalarTypeName(ScalarType t) {
  switch (t) {
    case ScalarType::UInt8: return "uint8";
    case ScalarType::Int8: return "int8";
    case ScalarType::UInt16: return "uint16";
    case ScalarType::Int16: return "int16";
    case ScalarType::UInt32: return "uint32";
    case ScalarType::Int32: return "int32";
    case ScalarType::Float32: return "float32";
    case ScalarType::Float64: return "float64";
  }
  return "unknown";
}

Volume::Volume(const ImageGeometry& geometry, ScalarType type)
    : geometry_(geometry), type_(type), bytes_(geometry.voxelCount() * scalarSize(type)) {}

double Volume::valueAt(std::size_t n) const {
  return dispatchScalars(*this, [n](const auto* p) { return static_cast<double>(p[n]); });
}

std::pair<double, double> Volume::range() const {
  if (voxelCount() == 0) return {0.0, 0.0};
  return dispatchScalars(*this, [this](const auto* p) {
    auto [lo, hi] = std::minmax_element(p, p + voxelCount());
    return std::pair<double, double>(static_cast<double>(*lo), static_cast<double>(*hi));
  });
}

}  // namespace fivrs
