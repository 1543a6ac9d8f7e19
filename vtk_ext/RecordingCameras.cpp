#include "RecordingCameras.h"

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include "HeadsetProfile.h"
#include "OffscreenRenderer.h"
#include "StereoRig.h"
#include "VolumeScene.h"

namespace fivrs {

RecordingCameras::RecordingCameras(RecordingCameraOptions options)
    : options_(options), renderer_(std::make_unique<OffscreenRenderer>(options.width, options.height)) {}

RecordingCameras::~RecordingCameras() = default;

void RecordingCameras::setDataset(std::shared_ptr<const Dataset> dataset) { renderer_->setDataset(std::move(dataset)); }

void RecordingCameras::setSettings(const RenderSettings& settings) {
  settings_ = settings;
  renderer_->setSettings(settings);
}

void RecordingCameras::updateVoxels(const VoxelBox& box) { renderer_->scene().updateVoxels(box); }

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
    scene.setOutput(IsoSurfaceShader::Output::FlatLabels);
    out.segmentation = renderer_->grab().rgb;
    scene.setOutput(IsoSurfaceShader::Output::Depth, options_.depthRangeMm);
    const std::vector<std::uint8_t> packed = renderer_->grab().rgb;
    scene.setOutput(IsoSurfaceShader::Output::Shaded);
    renderer_->setSettings(settings_);
    out.depthMm.resize(packed.size() / 3);
    for (std::size_t p = 0; p < out.depthMm.size(); ++p)
      out.depthMm[p] = decodeDepth(packed[3 * p], packed[3 * p + 1], packed[3 * p + 2], options_.depthRangeMm);
  }
  return out;
}

}  // namespace fivrs
