#pragma once
// What /metadata_v3 says about a recording's camera (MetadataV3.h), in a header without HDF5 so
// that the sessions which set it need not see HDF5.

namespace fivrs::recording {

// The camera a recording's images are (or would be) taken with: the recording cameras when the
// session records them (vtk_ext/RecordingCameras: the head camera's projection at their image
// size), else the main view's camera at FIVRS's image size.
struct RecordingCameraModel {
  int width = 640, height = 480;       // FIVRS recorded 640 x 480
  double verticalViewAngleDeg = 30.0;  // VTK's default view angle, the main view's unless changed
  double stereoBaselineMm = 0.0;       // distance between the stereo pair's eyes; 0: no pair recorded
  bool imagesRecorded = false;         // /vision_data holds images taken with this camera
};

}  // namespace fivrs::recording
