#pragma once
// The few Vec3 operations the metrics need, kept out of the global namespace (Vec3 is a plain
// std::array, so free operators on it would leak into every file that includes this).
#include <cmath>

#include "core/ImageGeometry.h"

namespace fivrs::sim::mvec {

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
// a + (b - a) * f
inline Vec3 lerp(const Vec3& a, const Vec3& b, double f) { return add(a, scale(sub(b, a), f)); }

}  // namespace fivrs::sim::mvec
