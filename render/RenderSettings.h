#pragma once
// How the 3D view draws a data set. One plain value shared by the Rendering dock, the 3D view,
// fivrs-cli render and fivrs-bench, so all of them draw the same picture for the same settings;
// the workstation saves it per data set (toJson / fromJson).
#include <array>
#include <string>
#include <vector>

namespace fivrs {

enum class RenderMode {
  Labels,        // each visible segment as an opaque (or translucent) coloured iso-surface
  LabelsOverCt,  // the same surfaces inside a faint direct volume rendering of the CT
  Dvr,           // direct volume rendering of the CT with a transfer function (preset)
};

// How iso-surface normals are smoothed (smoothingN = 0 switches smoothing off).
enum class SmoothingMethod {
  Fivrs,  // FIVRS's shader: average of N^3 central-difference gradients around each hit
  Fast,   // central differences of a pre-blurred copy of the field (same normals, ~no frame cost)
};

// How the key light's shadow is found (RenderSettings::shadows on).
enum class ShadowMethod {
  Map,         // a shadow map rendered from the light each frame, soft by PCF (ShadowMapPass)
  RayMarched,  // a ray towards the light from every shaded point, through the volume
};

// Phong: a key light and a headlight fill, both following the camera. Matcap: a studio clay look
// up by the eye-space normal. Lightmap: the operating room's light fixed to the patient (Lightmap.h)
// plus the key light.
enum class Lighting { Phong, Matcap, Lightmap };
enum class Background { Gradient, Black, Grey, White };

// One control point of the CT transfer function: colour and opacity at an image value.
struct TransferPoint {
  double value = 0.0;    // image units (HU for CT)
  double r = 1.0, g = 1.0, b = 1.0;
  double opacity = 0.0;  // 0..1 over one voxel length (so a look does not depend on spacing)
  bool operator==(const TransferPoint& o) const {
    return value == o.value && r == o.r && g == o.g && b == o.b && opacity == o.opacity;
  }
};

struct RenderSettings {
  RenderMode mode = RenderMode::Labels;
  std::string preset = "bone";            // CT preset name (CtPresets.h)
  std::vector<TransferPoint> transfer;    // the user's edit of the preset; empty = the preset's
  SmoothingMethod smoothingMethod = SmoothingMethod::Fast;
  int smoothingN = 3;                     // 0 = off, 1..5
  bool shadows = true;
  double shadowSoftness = 0.5;            // 0 hard .. 1 very soft penumbra
  // Ray-marched by default: on llvmpipe it costs 1.1 frames where the map costs 1.6 (fivrs-bench
  // shadow_*_frame_ratio); both look alike. Where no map can be made, ray-marched.
  ShadowMethod shadowMethod = ShadowMethod::RayMarched;
  Lighting lighting = Lighting::Phong;
  double sampleDistance = 0.0;            // ray step in mm; <= 0: half the smallest spacing
  Background background = Background::Gradient;
  bool cropEnabled = false;
  std::array<double, 6> crop{0, 1, 0, 1, 0, 1};  // kept part: fractions of i, j, k extents
  double ctOverlayOpacity = 0.35;         // LabelsOverCt: how strongly the CT shows (0..1)

  bool operator==(const RenderSettings& o) const;
  bool operator!=(const RenderSettings& o) const { return !(*this == o); }

  // Smoothing actually applied: 0 when off, else N clamped to 1..5.
  int effectiveSmoothingN() const;
};

constexpr int kMaxSmoothingN = 5;

// Stable spellings for settings files, the CLI and the Rendering dock.
const char* toString(RenderMode m);
const char* toString(SmoothingMethod m);
const char* toString(Lighting l);
const char* toString(ShadowMethod m);
const char* toString(Background b);
bool parseRenderMode(const std::string& s, RenderMode* out);
bool parseSmoothingMethod(const std::string& s, SmoothingMethod* out);
bool parseLighting(const std::string& s, Lighting* out);
bool parseShadowMethod(const std::string& s, ShadowMethod* out);
bool parseBackground(const std::string& s, Background* out);

// JSON round trip. fromJson keeps the fields of *out that the text lacks or spells wrongly (an
// older or hand-edited file never resets everything) and returns false when the text is not JSON.
std::string toJson(const RenderSettings& s);
bool fromJson(const std::string& json, RenderSettings* out);

}  // namespace fivrs
