#pragma once
// The HMD lens mapping of a HeadsetProfile on the CPU: the same arithmetic as
// resources/shaders/hmd_distortion.glsl (HmdDistortionPass sets the shader's uniforms from this
// class), so tests can predict where a point of an eye image lands on the panel.
//
// Coordinates are normalised to one eye's panel: (0, 0) its lower left corner, (1, 1) its upper
// right (GL texture convention, y up); a panel pixel (px, py) counted from the bottom is at
// ((px + 0.5) / width, (py + 0.5) / height). Eye images use the same normalisation.
#include <array>
#include <optional>

#include "HeadsetProfile.h"

namespace fivrs {

using Vec2 = std::array<double, 2>;

class LensDistortion {
 public:
  enum Eye { Left = 0, Right = 1 };

  explicit LensDistortion(const HeadsetProfile& profile);

  // The centre of distortion: where the lens axis meets the panel (mm from the lower left).
  Vec2 lensCenterMm(int eye) const;
  Vec2 lensCenter(int eye) const;  // normalised
  // Lens centre to the farther side edge, mm: panel radius 1 of the model.
  double warpRadiusMm() const { return warpRadius_; }
  Vec2 panelMm() const { return {width_, height_}; }
  // r_src / r at panel radius rho (in warp radii), per the profile's model.
  double radialFactor(double rho) const;
  // The largest panel radius (warp radii) of any panel corner, both eyes.
  double cornerRadius() const;

  // The eye-image point a panel point shows for channel 0 red, 1 green, 2 blue (may lie outside
  // 0..1: that panel point is black in that channel).
  Vec2 sourceFor(const Vec2& panel, int eye, int channel) const;
  // The inverse: the panel point that shows eye-image point `source` in that channel; empty when
  // it lies beyond the panel's corners.
  std::optional<Vec2> panelFor(const Vec2& source, int eye, int channel) const;

  // For the shader: k1, k2, k3, scale and the model (0 fivrs, 1 polynomial).
  std::array<float, 4> coefficients() const;
  int modelIndex() const { return model_ == DistortionModel::Fivrs ? 0 : 1; }
  const double* chroma() const { return chroma_; }

 private:
  double width_, height_, separation_, vertical_, warpRadius_;
  DistortionModel model_;
  double k1_, k2_, k3_, scale_;
  double chroma_[3];
};

}  // namespace fivrs
