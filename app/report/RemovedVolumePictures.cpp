#include "RemovedVolumePictures.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

#include "core/RemovedVolume.h"
#include "io/replay/ReplayCarving.h"

namespace fivrs::report {

RemovedView removedVolumeOf(const recording::Recording& rec, const std::string& anatomyPath) {
  const std::shared_ptr<Dataset> anatomy = recording::loadRecordedAnatomy(rec, anatomyPath);
  const std::vector<uint8_t> removed = recording::removedMaskAt(rec, anatomy->geometry());
  return {removedVolumeView(*anatomy, removed), removedExtent(removed, anatomy->geometry())};
}

namespace {

// Turns the reset camera towards the removed voxels: the same direction, its focal point at their
// centre, the distance at which a sphere around them (plus 3 mm) fills about half the view.
void lookAtRemoved(vtkCamera* camera, const ImageGeometry& g, const VoxelBox& box) {
  if (box.empty()) return;
  Vec3 lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
  for (int c = 0; c < 8; ++c) {
    const Vec3 ijk{double(c & 1 ? box.hi[0] : box.lo[0]), double(c & 2 ? box.hi[1] : box.lo[1]),
                   double(c & 4 ? box.hi[2] : box.lo[2])};
    const Vec3 p = g.indexToPhysical(ijk);
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  }
  double centre[3], radius = 3.0;
  for (int a = 0; a < 3; ++a) centre[a] = 0.5 * (lo[a] + hi[a]);
  radius += 0.5 * std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                            (hi[2] - lo[2]) * (hi[2] - lo[2]));
  double direction[3];
  camera->GetDirectionOfProjection(direction);
  const double halfAngle = 0.5 * camera->GetViewAngle() * 3.14159265358979323846 / 180.0;
  const double distance = 2.0 * radius / std::tan(halfAngle);
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] - direction[0] * distance, centre[1] - direction[1] * distance,
                      centre[2] - direction[2] * distance);
}

}  // namespace

bool renderViews(const RemovedView& view, int width, int height, const std::vector<View>& views,
                 std::vector<RgbImage>* out, std::string* why, RenderSettings settings, bool keepShadows) {
  if (!OffscreenRenderer::displayAvailable(why)) return false;
  OffscreenRenderer renderer(width, height);
  settings.mode = RenderMode::Labels;
  if (!keepShadows) settings.shadows = false;
  renderer.setSettings(settings);
  renderer.setDataset(view.dataset);
  vtkCamera* camera = renderer.renderer()->GetActiveCamera();
  lookAtRemoved(camera, view.dataset->geometry(), view.removed);
  renderer.renderer()->ResetCameraClippingRange();
  // Each view turns from the reset (anterior) camera.
  double position[3], focal[3], up[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  for (const View& v : views) {
    camera->SetPosition(position);
    camera->SetFocalPoint(focal);
    camera->SetViewUp(up);
    camera->Azimuth(v.azimuthDeg);
    camera->Elevation(v.elevationDeg);
    camera->OrthogonalizeViewUp();
    out->push_back(renderer.grab());
  }
  return true;
}

QImage toImage(const RgbImage& rgb) {
  QImage image(rgb.width, rgb.height, QImage::Format_RGB888);
  for (int y = 0; y < rgb.height; ++y)
    std::copy_n(&rgb.rgb[std::size_t(y) * std::size_t(rgb.width) * 3], std::size_t(rgb.width) * 3, image.scanLine(y));
  return image;
}

}  // namespace fivrs::report
