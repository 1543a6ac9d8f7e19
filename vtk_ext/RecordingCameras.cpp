#include "RecordingCameras.h"

#include <vtkAssembly.h>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <cstring>

#include "DrillActor.h"
#include "render/HeadsetProfile.h"
#include "OffscreenRenderer.h"
#include "StereoRig.h"
#include "VolumeScene.h"

namespace fivrs {

RecordingCameras::RecordingCameras(RecordingCameraOptions options)
    : options_(options),
      renderer_(std::make_unique<OffscreenRenderer>(options.width, options.height)),
      drill_(std::make_unique<DrillActor>()) {
  drill_->setVisible(false);
  renderer_->renderer()->AddActor(drill_->prop());
}

RecordingCameras::~RecordingCameras() = default;

void RecordingCameras::setDataset(std::shared_ptr<const Dataset> dataset) { renderer_->setDataset(std::move(dataset)); }

void RecordingCameras::setSettings(const RenderSettings& settings) {
  settings_ = settings;
  renderer_->setSettings(settings);
}

void RecordingCameras::updateVoxels(const VoxelBox& box) { renderer_->scene().updateVoxels(box); }

void RecordingCameras::setDrill(const Vec3& tip, const Vec3& axis, double burrDiameterMm, bool diamond, bool running,
                                bool warning) {
  placeDrill(*drill_, renderer_->scene(), tip, axis, burrDiameterMm, diamond, running, warning);
}

void RecordingCameras::hideDrill() { removeDrill(*drill_, renderer_->scene()); }

float RecordingCameras::decodeDepth(std::uint8_t r, std::uint8_t g, std::uint8_t b, double rangeMm) {
  const double v = double(r) * 65536.0 + double(g) * 256.0 + double(b);
  return float(v / 16777215.0 * rangeMm);
}

CameraFrame RecordingCameras::capture(vtkCamera* head, double time) {
  CameraFrame out;
  out.time = time;
  out.width = options_.width;
  out.height = options_.height;
  vtkCamera* camera = renderer_->renderer()->GetActiveCamera();
  VolumeScene& scene = renderer_->scene();
  const double aspect = double(options_.width) / double(options_.height);
  if (options_.stereo) {
    HeadsetProfile rig;  // only the stereo geometry is used: the baseline, converging on the focus
    rig.ipdMm = options_.baselineMm;
    rig.convergenceMm = 0.0;
    rig.verticalFovDeg = 0.0;
    for (int eye = 0; eye < 2; ++eye) {
      StereoRig::apply(StereoRig::eyeView(head, rig, eye, aspect), camera);
      (eye == 0 ? out.left : out.right) = renderer_->grab().rgb;
    }
  }
  if (options_.segmentation) {
    camera->UseExplicitProjectionTransformMatrixOff();
    camera->SetPosition(head->GetPosition());
    camera->SetFocalPoint(head->GetFocalPoint());
    camera->SetViewUp(head->GetViewUp());
    camera->SetViewAngle(head->GetViewAngle());
    camera->SetClippingRange(head->GetClippingRange());
    camera->SetParallelProjection(head->GetParallelProjection());
    // Flat labels on black. The mode stays (changing it would repack the volume): the shader
    // skips the CT overlay for these outputs.
    RenderSettings flat = settings_;
    flat.background = Background::Black;
    flat.shadows = false;
    renderer_->setSettings(flat);
    const bool drill = drill_->visible();
    drill_->setVisible(false);  // the volume's flat outputs alone; the drill is added below
    scene.setOutput(IsoSurfaceShader::Output::FlatLabels);
    out.segmentation = renderer_->grab().rgb;
    scene.setOutput(IsoSurfaceShader::Output::Depth, options_.depthRangeMm);
    const std::vector<std::uint8_t> packed = renderer_->grab().rgb;
    scene.setOutput(IsoSurfaceShader::Output::Shaded);
    out.depthMm.resize(packed.size() / 3);
    for (std::size_t p = 0; p < out.depthMm.size(); ++p)
      out.depthMm[p] = decodeDepth(packed[3 * p], packed[3 * p + 1], packed[3 * p + 2], options_.depthRangeMm);
    drill_->setVisible(drill);
    if (drill) addDrillTo(out, camera);
    renderer_->setSettings(settings_);
  }
  return out;
}

void RecordingCameras::addDrillTo(CameraFrame& out, vtkCamera* camera) {
  vtkVolume* volume = renderer_->scene().volume();
  const int volumeVisible = volume ? volume->GetVisibility() : 0;
  if (volume) volume->SetVisibility(0);
  const std::vector<float> z = renderer_->grabDepthBuffer();
  if (volume) volume->SetVisibility(volumeVisible);
  const int w = options_.width, h = options_.height;
  if (z.size() != std::size_t(w) * h) return;
  // Window depth -> view space through the inverse projection (perspective or parallel alike);
  // the depth image holds the distance along the view axis, as the volume's does.
  vtkNew<vtkMatrix4x4> unproject;
  vtkMatrix4x4::Invert(camera->GetProjectionTransformMatrix(double(w) / double(h), -1, 1), unproject);
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col) {
      const std::size_t p = std::size_t(row) * w + col;
      if (z[p] >= 1.0f) continue;  // no drill here
      const double ndc[4] = {(col + 0.5) / w * 2 - 1, 1 - (row + 0.5) / h * 2, 2.0 * z[p] - 1, 1};
      double view[4];
      unproject->MultiplyPoint(ndc, view);
      const float depth = float(-view[2] / view[3]);
      if (out.depthMm[p] > 0.0f && out.depthMm[p] <= depth) continue;  // the anatomy is in front
      out.depthMm[p] = depth;
      std::memcpy(&out.segmentation[3 * p], kDrillSegmentationRgb, 3);
    }
}

}  // namespace fivrs
