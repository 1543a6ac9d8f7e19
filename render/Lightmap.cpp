#include "Lightmap.h"

#include <cmath>

namespace fivrs {

namespace {

// The real SH basis up to order 2 at unit direction d, with its normalisation constants.
std::array<double, 9> basis(const std::array<double, 3>& d) {
  const double x = d[0], y = d[1], z = d[2];
  return {0.282095,         0.488603 * y,     0.488603 * z,     0.488603 * x,         1.092548 * x * y,
          1.092548 * y * z, 0.315392 * (3 * z * z - 1), 1.092548 * x * z, 0.546274 * (x * x - y * y)};
}

}  // namespace

std::array<double, 3> Lightmap::radiance(const std::array<double, 3>& d) {
  // LPS: +z superior, -y anterior. A cool ceiling, a warm floor bounce, a bright lamp
  // anterior-superior (where an OR lamp hangs over a supine patient's head), dim walls.
  const double up = d[2];
  const double ceiling = std::max(up, 0.0), floor = std::max(-up, 0.0);
  const double lamp[3] = {0.0, -0.45, 0.89};
  const double toLamp = d[0] * lamp[0] + d[1] * lamp[1] + d[2] * lamp[2];
  const double spot = std::pow(std::max(toLamp, 0.0), 24.0) * 6.0;
  std::array<double, 3> rgb;
  const double wall[3] = {0.16, 0.17, 0.19}, sky[3] = {0.55, 0.60, 0.68}, ground[3] = {0.10, 0.08, 0.06},
               lampColour[3] = {1.0, 0.96, 0.88};
  for (int c = 0; c < 3; ++c)
    rgb[c] = wall[c] + sky[c] * ceiling * ceiling + ground[c] * floor + lampColour[c] * spot;
  return rgb;
}

const std::array<std::array<double, 3>, 9>& Lightmap::irradianceSh() {
  static const std::array<std::array<double, 3>, 9> coefficients = [] {
    // Radiance projected on the basis (midpoint rule over theta, phi), then convolved with the
    // clamped cosine (band factors pi, 2pi/3, pi/4) and multiplied by the basis constants so the
    // shader evaluates plain polynomials.
    std::array<std::array<double, 3>, 9> l{};
    const int nt = 96, np = 192;
    for (int i = 0; i < nt; ++i) {
      const double theta = (i + 0.5) * M_PI / nt;
      const double weight = std::sin(theta) * (M_PI / nt) * (2 * M_PI / np);
      for (int j = 0; j < np; ++j) {
        const double phi = (j + 0.5) * 2 * M_PI / np;
        const std::array<double, 3> d{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
        const auto y = basis(d);
        const auto r = radiance(d);
        for (int k = 0; k < 9; ++k)
          for (int c = 0; c < 3; ++c) l[k][c] += r[c] * y[k] * weight;
      }
    }
    const double band[9] = {M_PI, 2 * M_PI / 3, 2 * M_PI / 3, 2 * M_PI / 3, M_PI / 4, M_PI / 4, M_PI / 4, M_PI / 4, M_PI / 4};
    const double constant[9] = {0.282095, 0.488603, 0.488603, 0.488603, 1.092548, 1.092548, 0.315392, 1.092548, 0.546274};
    for (int k = 0; k < 9; ++k)
      for (int c = 0; c < 3; ++c) l[k][c] *= band[k] * constant[k] / M_PI;  // / pi: irradiance -> outgoing for albedo 1
    return l;
  }();
  return coefficients;
}

std::array<double, 3> Lightmap::irradiance(const std::array<double, 3>& n) {
  const double x = n[0], y = n[1], z = n[2];
  const double poly[9] = {1, y, z, x, x * y, y * z, 3 * z * z - 1, x * z, x * x - y * y};
  std::array<double, 3> e{0, 0, 0};
  const auto& c = irradianceSh();
  for (int k = 0; k < 9; ++k)
    for (int ch = 0; ch < 3; ++ch) e[ch] += c[k][ch] * poly[k];
  return e;
}

}  // namespace fivrs
