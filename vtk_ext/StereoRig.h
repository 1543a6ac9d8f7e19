#pragma once
// Per-eye views of the HMD output from the mono (head) camera: eyes at -IPD/2 and +IPD/2 along the
// camera's right vector, looking parallel to it (not toed in), each with an asymmetric (off-axis)
// frustum through the head frustum's window on the zero-parallax plane. A point on that plane
// lands on the same eye-image position in both eyes; a point at depth z (along the view
// direction) has the horizontal disparity, right minus left in eye-image widths,
//     d = ipd * (1 - D / z) / (2 * D * tan(vfov / 2) * aspect)        D: convergence distance
// (positive: farther than the plane). The eye cameras get an explicit projection matrix, so VTK
// draws exactly these frusta whatever the renderer's aspect ratio.
#include <array>
#include <optional>

#include "render/HeadsetProfile.h"
#include "render/LensDistortion.h"
#include "core/ImageGeometry.h"

class vtkCamera;

namespace fivrs {

struct EyeView {
  Vec3 position{0, 0, 0}, focalPoint{0, 0, -1}, viewUp{0, 1, 0};
  Vec3 right{1, 0, 0};              // the head's right vector (eye offset direction)
  double nearMm = 1, farMm = 1000;  // the head camera's clipping range (depths are the same)
  double frustum[4] = {-1, 1, -1, 1};  // left, right, bottom, top on the near plane (eye coords)
  std::array<double, 16> projection{};  // row-major, OpenGL convention: clip = P * eye
  double fovDeg = 30;
};

class StereoRig {
 public:
  // eye: 0 left, 1 right; aspect: eye image width / height.
  static EyeView eyeView(vtkCamera* head, const HeadsetProfile& profile, int eye, double aspect);
  // Places a camera at the eye with the view's projection.
  static void apply(const EyeView& view, vtkCamera* camera);

  // The zero-parallax distance and vertical field of view actually used for this camera.
  static double convergenceDistance(vtkCamera* head, const HeadsetProfile& profile);
  static double verticalFovDeg(vtkCamera* head, const HeadsetProfile& profile);

  // A world point in normalised eye-image coordinates (0..1, y up); empty behind the eye.
  static std::optional<Vec2> project(const EyeView& view, const Vec3& world);
  // The formula above.
  static double predictedDisparity(double ipdMm, double convergenceMm, double depthMm, double vfovDeg,
                                   double aspect);
};

}  // namespace fivrs
