#pragma once
// A head-mounted display as the HMD output needs it: the per-eye panel (pixels and millimetres),
// the stereo rig (IPD, zero-parallax distance, field of view) and the lens (radial distortion
// and chromatic aberration), kept in a small JSON file (resources/headsets/*.json) or taken from
// a built-in preset ("vive-pro", "generic").
//
// Lens model, per eye, in millimetres on that eye's panel (y up, origin at the bottom left):
//   lens centre  c = (screen_width - lens_separation / 2, lens_vertical)   left eye
//                c = (lens_separation / 2,                lens_vertical)   right eye
//   warp radius  R = max(c.x, screen_width - c.x)   (lens centre to the farther side edge)
//   for a panel point p:  r = (p - c) / R,  rho = |r|
//     "fivrs":       r_src = r * (scale + k3 rho + k2 rho^2 + k1 rho^3)   (FIVRS / OpenHMD order)
//     "polynomial":  r_src = r * scale * (1 + k1 rho^2 + k2 rho^4 + k3 rho^6)
//   the panel point shows the eye image at c + chroma[channel] * R * r_src (black outside it).
// The "fivrs" model is the one FIVRS's AMBF HMD plugin used with the Vive Pro coefficients
// 0.098 / 0.324 / -0.241 / 0.89 (its HmdWarpParam a, b, c, d); LensDistortion.h implements it on
// the CPU, resources/shaders/hmd_distortion.glsl on the GPU.
#include <string>
#include <vector>

namespace fivrs {

enum class DistortionModel { Fivrs, Polynomial };

struct HeadsetProfile {
  std::string name = "generic";
  std::string description;
  // Per-eye panel in pixels: its aspect ratio shapes each eye image, and a fullscreen HMD window
  // is 2 * eyeWidth x eyeHeight.
  int eyeWidth = 1080, eyeHeight = 1200;
  // Eyes rendered at this fraction of the eye viewport's pixels (speed on slow GPUs), 0 < s <= 1.
  double renderScale = 1.0;
  double ipdMm = 63.0;
  // Distance (mm) of the zero-parallax plane from the head; 0: the camera's focal distance, so the
  // point the view is centred on has no disparity whatever the zoom.
  double convergenceMm = 0.0;
  // Vertical field of view of each (undistorted) eye image; 0: the camera's view angle.
  double verticalFovDeg = 100.0;
  // Physical panel per eye and where the lens sits on it.
  double screenWidthMm = 61.2, screenHeightMm = 68.0;
  double lensSeparationMm = 61.2;
  double lensVerticalMm = -1.0;  // from the panel's bottom edge; < 0: half the panel height
  DistortionModel model = DistortionModel::Polynomial;
  double k1 = 0.22, k2 = 0.24, k3 = 0.0, scale = 0.75;
  // Radial scale of the red, green and blue samples (lateral chromatic aberration correction).
  double chroma[3] = {0.996, 1.0, 1.014};

  double lensVertical() const { return lensVerticalMm < 0 ? 0.5 * screenHeightMm : lensVerticalMm; }
  double eyeAspect() const { return double(eyeWidth) / double(eyeHeight); }
  bool operator==(const HeadsetProfile& o) const;
  bool operator!=(const HeadsetProfile& o) const { return !(*this == o); }

  // Built-in presets; false (profile untouched) for an unknown name.
  static bool preset(const std::string& name, HeadsetProfile* out);
  static std::vector<std::string> presetNames();

  // Parses a profile. Missing fields keep the defaults above (the "generic" preset); unknown
  // fields, wrong types and values out of range are errors. On failure returns false with one
  // line in *error naming the source, the field and what to do.
  static bool fromJson(const std::string& text, HeadsetProfile* out, std::string* error,
                       const std::string& source = "headset profile");
  static bool fromJsonFile(const std::string& path, HeadsetProfile* out, std::string* error);
  // A path or a preset name ("vive-pro"): what --profile accepts.
  static bool load(const std::string& pathOrPreset, HeadsetProfile* out, std::string* error);
  std::string toJson() const;

  // Checks ranges (and that the lens mapping does not fold over); "" when valid.
  std::string validate() const;
};

const char* toString(DistortionModel m);

}  // namespace fivrs
