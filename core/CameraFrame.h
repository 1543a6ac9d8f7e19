#pragma once
// One capture of the session's recording cameras (vtk_ext/RecordingCameras renders it, the
// recorder writes it to /vision_data): plain data, so neither side depends on the other.
#include <cstdint>
#include <vector>

namespace fivrs {

// The drill's colour in the segmentation image (no segment's colour unless a segmentation
// chooses this grey; the gaze analysis then says so).
inline constexpr std::uint8_t kDrillSegmentationRgb[3] = {128, 128, 128};

struct CameraFrame {
  double time = 0.0;  // session clock (s), the clock of every recorded group
  int width = 0, height = 0;
  // H x W x 3 RGB, rows top to bottom; empty when that camera is off.
  std::vector<std::uint8_t> left, right, segmentation;
  std::vector<float> depthMm;  // H x W; 0 where the ray hits no surface
};

}  // namespace fivrs
