#include "LensDistortion.h"

#include <algorithm>
#include <cmath>

namespace fivrs {

LensDistortion::LensDistortion(const HeadsetProfile& p)
    : width_(p.screenWidthMm),
      height_(p.screenHeightMm),
      separation_(p.lensSeparationMm),
      vertical_(p.lensVertical()),
      model_(p.model),
      k1_(p.k1),
      k2_(p.k2),
      k3_(p.k3),
      scale_(p.scale),
      chroma_{p.chroma[0], p.chroma[1], p.chroma[2]} {
  // FIVRS's WarpScale: radius 1 reaches the panel edge farther from the lens centre, so the
  // model's coefficients mean the same on both eyes.
  const double cx = width_ - 0.5 * separation_;
  warpRadius_ = std::max({cx, width_ - cx, 1e-6});
}

Vec2 LensDistortion::lensCenterMm(int eye) const {
  // The lenses sit lens_separation apart across the two panels, which abut at the nose: the left
  // eye's lens is that far from the right edge of the left panel, mirrored on the right.
  const double half = 0.5 * separation_;
  return {eye == Left ? width_ - half : half, vertical_};
}

Vec2 LensDistortion::lensCenter(int eye) const {
  const Vec2 c = lensCenterMm(eye);
  return {c[0] / width_, c[1] / height_};
}

double LensDistortion::radialFactor(double rho) const {
  if (model_ == DistortionModel::Fivrs) return scale_ + rho * (k3_ + rho * (k2_ + rho * k1_));
  const double r2 = rho * rho;
  return scale_ * (1.0 + r2 * (k1_ + r2 * (k2_ + r2 * k3_)));
}

double LensDistortion::cornerRadius() const {
  const Vec2 c = lensCenterMm(Left);  // the right eye is its mirror image
  double best = 0.0;
  for (double x : {0.0, width_})
    for (double y : {0.0, height_}) best = std::max(best, std::hypot(x - c[0], y - c[1]) / warpRadius_);
  return best;
}

Vec2 LensDistortion::sourceFor(const Vec2& panel, int eye, int channel) const {
  const Vec2 c = lensCenterMm(eye);
  const double rx = (panel[0] * width_ - c[0]) / warpRadius_;
  const double ry = (panel[1] * height_ - c[1]) / warpRadius_;
  const double g = radialFactor(std::hypot(rx, ry)) * chroma_[channel] * warpRadius_;
  return {(c[0] + rx * g) / width_, (c[1] + ry * g) / height_};
}

std::optional<Vec2> LensDistortion::panelFor(const Vec2& source, int eye, int channel) const {
  const Vec2 c = lensCenterMm(eye);
  const double dx = source[0] * width_ - c[0], dy = source[1] * height_ - c[1];
  const double target = std::hypot(dx, dy) / (warpRadius_ * chroma_[channel]);
  if (target == 0.0) return Vec2{c[0] / width_, c[1] / height_};
  // rho * g(rho) grows with rho up to the corners (HeadsetProfile::validate): bisect it.
  double lo = 0.0, hi = cornerRadius();
  if (hi * radialFactor(hi) < target) return std::nullopt;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid * radialFactor(mid) < target ? lo : hi) = mid;
  }
  const double rho = 0.5 * (lo + hi), s = rho * warpRadius_ / std::hypot(dx, dy);
  return Vec2{(c[0] + dx * s) / width_, (c[1] + dy * s) / height_};
}

std::array<float, 4> LensDistortion::coefficients() const {
  return {float(k1_), float(k2_), float(k3_), float(scale_)};
}

}  // namespace fivrs
