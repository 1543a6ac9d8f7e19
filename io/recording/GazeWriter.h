#pragma once
// The eye tracker's groups of a batch file (INTERFACES.md `/gaze_data/`), created with the file
// when the session has an eye tracker (RecorderOptions::gaze): SWMR writing allows no new
// datasets later, so every group exists from the start, empty until samples come.
//   /gaze_data/gaze/        time_stamp, norm_pos (N,2), confidence, gaze_point_3d (N,3): NaN
//                           rows where the tracker sent no 3D point
//   /gaze_data/pupil_<eye>/ time_stamp, diameter, confidence; and (extension) diameter_is_mm
//                           (N) uint8: 1 when diameter is Pupil's diameter_3d in mm, 0 when it
//                           is its 2D diameter in eye-image pixels
#include <H5Cpp.h>

#include <array>
#include <memory>
#include <vector>

#include "GroupWriters.h"
#include "StorageLayout.h"
#include "sim/streams/GazeSample.h"

namespace fivrs::recording {

class GazeWriter : public GroupWriter {
 public:
  GazeWriter(H5::H5File& file, const StorageLayout& layout);
  void add(const sim::GazeSample& s);

 private:
  Hdf5Column *time_, *norm_, *confidence_, *point3d_;
};

class PupilWriter : public GroupWriter {
 public:
  PupilWriter(H5::H5File& file, int eye, const StorageLayout& layout);
  void add(const sim::PupilSample& s);

 private:
  Hdf5Column *time_, *diameter_, *confidence_, *isMm_;
};

// gaze, pupil_0 and pupil_1 of one file.
class GazeGroups {
 public:
  static constexpr int kEyes = 2;  // Pupil's eye ids 0 and 1
  GazeGroups(H5::H5File& file, const StorageLayout& layout);
  void add(const sim::GazeSample& s) { gaze_->add(s); }
  // False (nothing written) for an eye id other than 0 and 1.
  bool add(const sim::PupilSample& s);
  std::vector<GroupWriter*> writers() const;
  std::size_t pendingRows() const;

 private:
  std::unique_ptr<GazeWriter> gaze_;
  std::array<std::unique_ptr<PupilWriter>, kEyes> pupils_;
};

}  // namespace fivrs::recording
