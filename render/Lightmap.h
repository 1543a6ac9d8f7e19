#pragma once
// The lightmap lighting mode: an operating-room environment fixed to the patient (LPS), not to the
// camera, baked into the 9 coefficients of its irradiance in spherical harmonics (Ramamoorthi and
// Hanrahan's order-2 irradiance map), which the ray caster evaluates per normal. Turning the view
// round the anatomy then shows it under the same room light: the superior side under the bright
// overhead lamp and ceiling, the inferior side in the dim bounce from below. The key light (the
// shadow caster, which follows the camera) is added on top, so shadows still show.
#include <array>

namespace fivrs {

struct Lightmap {
  // Radiance of the room seen in LPS direction d (unit): ceiling, the overhead lamp anterior-
  // superior of the patient, floor and walls. RGB.
  static std::array<double, 3> radiance(const std::array<double, 3>& d);
  // Its irradiance as 9 SH coefficients (RGB each), already convolved with the clamped cosine:
  // E(n) = sum_i c_i Y_i(n) with Y_0..8 = 1, y, z, x, xy, yz, 3z^2 - 1, xz, x^2 - y^2 (the
  // constant factors are folded into the coefficients). Integrated numerically once.
  static const std::array<std::array<double, 3>, 9>& irradianceSh();
  // E(n) evaluated on the CPU (tests; the shader does the same).
  static std::array<double, 3> irradiance(const std::array<double, 3>& n);
};

}  // namespace fivrs
