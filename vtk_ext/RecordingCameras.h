#pragma once
// The session's extra cameras, rendered offscreen and never shown: a stereo pair for the
// recording (its own baseline, off-axis like the HMD's eyes, converging on the head camera's
// focal point), and a segmentation camera at the head camera with each surface's exact segment
// colour and a depth image in mm. Depth is computed on the GPU (the ray caster's first hit along
// the view axis, packed in 24 bits) and decoded here. All four images come from one offscreen
// window over its own copy of the scene, which follows the drilling through updateVoxels(). The
// session's drill is in every image: shaded in the stereo pair, kDrillSegmentationRgb in the
// segmentation image and its distance in the depth image (from the depth buffer of a render of
// the drill alone), where it is in front of the anatomy.
#include <cstdint>
#include <memory>
#include <vector>

#include "render/RenderSettings.h"
#include "core/CameraFrame.h"
#include "core/Dataset.h"

class vtkCamera;

namespace fivrs {

class DrillActor;
class OffscreenRenderer;

struct RecordingCameraOptions {
  int width = 640, height = 480;  // FIVRS recorded 640 x 480
  bool stereo = true;
  bool segmentation = true;       // segmentation and depth
  double baselineMm = 24.0;       // a surgical microscope's stereo base
  double depthRangeMm = 2000.0;   // depths beyond read as this (24-bit steps of 0.12 um)
};

class RecordingCameras {
 public:
  explicit RecordingCameras(RecordingCameraOptions options = {});
  ~RecordingCameras();
  RecordingCameras(const RecordingCameras&) = delete;
  RecordingCameras& operator=(const RecordingCameras&) = delete;

  const RecordingCameraOptions& options() const { return options_; }
  // The anatomy (its own upload, once); the stereo pair draws with `settings`, the
  // segmentation camera always as flat labels.
  void setDataset(std::shared_ptr<const Dataset> dataset);
  void setSettings(const RenderSettings& settings);
  // Drilled voxels: repacked now, uploaded at the next capture (only the box).
  void updateVoxels(const VoxelBox& box);
  // The drill at its pose (as View3DWidget::setDrill); hidden until set.
  void setDrill(const Vec3& tip, const Vec3& axis, double burrDiameterMm, bool diamond, bool running, bool warning);
  void hideDrill();
  // Renders every camera from the head camera's pose and projection (vertical view angle).
  CameraFrame capture(vtkCamera* head, double time);

  // The depth packing the shader uses, decoded (for tests).
  static float decodeDepth(std::uint8_t r, std::uint8_t g, std::uint8_t b, double rangeMm);

 private:
  // Paints the drill, where it is in front of the anatomy, into the segmentation and depth
  // images the volume made (the camera is the head camera).
  void addDrillTo(CameraFrame& out, vtkCamera* camera);

  RecordingCameraOptions options_;
  RenderSettings settings_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::unique_ptr<DrillActor> drill_;
};

}  // namespace fivrs
