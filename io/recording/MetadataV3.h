#pragma once
// /metadata_v3 of one batch file: the FIVRS v3 metadata (FIVRS's scripts/data_record.py and its
// "New Data Structure Format.md"), so the FIVRS lab's own tools can read our recordings:
// camera_intrinsic (3,3), camera_extrinsic (4,4), baseline (when a stereo pair is recorded),
// voxel_volume (attribute units) and README, the conventions in words. Our own /metadata stays
// (MetadataIo.h); this group only restates what a FIVRS reader expects, in FIVRS's names.
#include <H5Cpp.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "RecordingCamera.h"
#include "RecordingMetadata.h"

namespace fivrs::recording {


// Row-major pinhole matrix as FIVRS computes it: f = H / (2 tan(fva / 2)) in pixels for both
// axes (square pixels), principal point at (W / 2, H / 2).
std::array<double, 9> cameraIntrinsic(const RecordingCameraModel& camera);
// Row-major T_cv_camera: takes points from the frame of the recorded camera_pose (VTK/OpenGL:
// x right, y up, looking along -z) to OpenCV's (x right, y down, looking along +z). FIVRS's
// camera_extrinsic plays this role (its T_cv_ambf, "pre-multiplies recorded poses").
std::array<double, 16> cameraExtrinsic();

// voxels_removed/voxel_color: the RGBA of the removed voxel's segment, by its layer and label value
// (the segment table is small: a linear search beats a map), white for unlabelled material.
class VoxelColours {
 public:
  explicit VoxelColours(const RecordingMetadata& meta);
  std::array<std::uint8_t, 4> of(int32_t layer, int32_t label) const;

 private:
  struct Entry {
    int32_t layer, label;
    std::array<std::uint8_t, 4> rgba;
  };
  std::vector<Entry> entries_;
};

// Writes the group; called while the file is created (SWMR allows no new objects later).
void writeMetadataV3(H5::H5File& file, const RecordingMetadata& meta, const RecordingCameraModel& camera);

}  // namespace fivrs::recording
