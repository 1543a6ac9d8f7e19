#pragma once
// The shader side of the 3D view: installs the embedded GLSL (resources/shaders/) as replacements
// in VTK 9.1's ray-cast shader and sets its uniforms. Everything a user changes interactively
// (segment colour/visibility/opacity, smoothing, shadows, lighting, crop box, transfer function,
// the drill's shadow) is a uniform, so none of it rebuilds the shader or uploads the volume.
#include <array>
#include <vector>

#include "render/RenderSettings.h"
#include "core/ImageGeometry.h"
#include "core/Segment.h"

class vtkVolume;

namespace fivrs {

// The drill as a shadow caster, in LPS mm: a burr sphere at the tip and a shaft cylinder from
// the tip towards the handle.
struct ToolShadow {
  bool enabled = false;
  Vec3 tip{0, 0, 0};
  Vec3 axis{0, 0, 1};        // from the tip towards the handle (normalised by the shader side)
  double burrRadius = 2.0;   // mm
  double shaftRadius = 1.0;  // mm
  double shaftLength = 60.0; // mm
  bool operator==(const ToolShadow& o) const {
    return enabled == o.enabled && tip == o.tip && axis == o.axis && burrRadius == o.burrRadius &&
           shaftRadius == o.shaftRadius && shaftLength == o.shaftLength;
  }
};

class IsoSurfaceShader {
 public:
  enum class Mode { Labels = 0, LabelsOverCt = 1, Dvr = 2 };

  // Adds the replacements to the volume's shader property (once per volume).
  static void install(vtkVolume* volume);
  // The key light (the shadow caster), a unit vector in eye coordinates towards the light: above
  // and to the left of the viewer, travelling with the camera.
  static std::array<double, 3> keyLightEye();

  explicit IsoSurfaceShader(vtkVolume* volume) : volume_(volume) {}

  // Colour, opacity x visible3D per label value of layer 0 (the first segment of each value).
  // Any hidden or translucent segment switches the shader to its per-label path.
  void setSegments(const std::vector<Segment>& segments);
  void setMode(Mode mode);
  // Smoothing, shadows, lighting, material.
  void setAppearance(const RenderSettings& s);
  // Kept part of the volume, as fractions of the i, j, k extents (0..1 each).
  void setCrop(bool enabled, const std::array<double, 6>& fractions, const Index3& dims);
  // Transfer function sampled over the packed intensity range [lo, hi]; opacities are per
  // unitMm of ray (one voxel), and overlay scales them in LabelsOverCt mode.
  void setTransfer(const std::vector<TransferPoint>& points, double lo, double hi, double unitMm,
                   double overlay);
  void setTool(const ToolShadow& tool);
  // What a pixel holds: the shaded picture; each first surface's segment colour, unlit (a
  // segmentation camera); or its depth along the view axis, packed as
  // (r * 65536 + g * 256 + b) / (2^24 - 1) * depthRangeMm (0: no surface). Label modes only.
  enum class Output { Shaded = 0, FlatLabels = 1, Depth = 2 };
  void setOutput(Output output, double depthRangeMm = 2000.0);

  bool perLabelPath() const { return perLabelPath_; }

 private:
  vtkVolume* volume_;
  bool perLabelPath_ = false;
};

}  // namespace fivrs
