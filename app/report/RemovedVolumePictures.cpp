#include "RemovedVolumePictures.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "core/RemovedVolume.h"
#include "io/replay/ReplayCarving.h"

namespace fivrs::report {

std::shared_ptr<const Dataset> removedVolumeOf(const recording::Recording& rec, const std::string& anatomyPath) {
  const std::shared_ptr<Dataset> anatomy = recording::loadRecordedAnatomy(rec, anatomyPath);
  return removedVolumeView(*anatomy, recording::removedMaskAt(rec, anatomy->geometry()));
}

bool renderViews(std::shared_ptr<const Dataset> dataset, int width, int height, const std::vector<View>& views,
                 std::vector<RgbImage>* out, std::string* why) {
  if (!OffscreenRenderer::displayAvailable(why)) return false;
  OffscreenRenderer renderer(width, height);
  RenderSettings settings;
  settings.mode = RenderMode::Labels;
  // The removed voxels lie inside the (faint) intact anatomy, which would shade them all.
  settings.shadows = false;
  renderer.setSettings(settings);
  renderer.setDataset(std::move(dataset));
  vtkCamera* camera = renderer.renderer()->GetActiveCamera();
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

}  // namespace fivrs::report
