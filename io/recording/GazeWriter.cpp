#include "GazeWriter.h"

#include <cmath>
#include <cstdint>
#include <string>

#include "RecordingSchema.h"

namespace fivrs::recording {

// As in GroupWriters.cpp: the C++ API's type constants are used where needed, never kept.
#define kF64 H5::PredType::NATIVE_DOUBLE
#define kU8 H5::PredType::NATIVE_UINT8

GazeWriter::GazeWriter(H5::H5File& file, const StorageLayout& layout)
    : GroupWriter(file, kGazeGroup),
      // ~120..200 rows/s from Pupil Capture: the pose layout's chunks suit them.
      time_(column(column::kTimeStamp, kF64, 0, layout.continuous)),
      norm_(column(column::kNormPos, kF64, 2, layout.continuous)),
      confidence_(column(column::kConfidence, kF64, 0, layout.continuous)),
      point3d_(column(column::kGazePoint3d, kF64, 3, layout.continuous)) {}

void GazeWriter::add(const sim::GazeSample& s) {
  const double norm[2] = {s.normX, s.normY};
  const double point[3] = {s.has3d ? s.point3d[0] : NAN, s.has3d ? s.point3d[1] : NAN, s.has3d ? s.point3d[2] : NAN};
  time_->add(&s.time);
  norm_->add(norm);
  confidence_->add(&s.confidence);
  point3d_->add(point);
}

PupilWriter::PupilWriter(H5::H5File& file, int eye, const StorageLayout& layout)
    : GroupWriter(file, std::string(kPupilGroupPrefix) + std::to_string(eye)),
      time_(column(column::kTimeStamp, kF64, 0, layout.continuous)),
      diameter_(column(column::kDiameter, kF64, 0, layout.continuous)),
      confidence_(column(column::kConfidence, kF64, 0, layout.continuous)),
      isMm_(column(column::kDiameterIsMm, kU8, 0, layout.continuous)) {}

void PupilWriter::add(const sim::PupilSample& s) {
  const uint8_t mm = s.millimetres ? 1 : 0;
  time_->add(&s.time);
  diameter_->add(&s.diameter);
  confidence_->add(&s.confidence);
  isMm_->add(&mm);
}

GazeGroups::GazeGroups(H5::H5File& file, const StorageLayout& layout)
    : gaze_(std::make_unique<GazeWriter>(file, layout)) {
  for (int eye = 0; eye < kEyes; ++eye) pupils_[std::size_t(eye)] = std::make_unique<PupilWriter>(file, eye, layout);
}

bool GazeGroups::add(const sim::PupilSample& s) {
  if (s.eye < 0 || s.eye >= kEyes) return false;
  pupils_[std::size_t(s.eye)]->add(s);
  return true;
}

std::vector<GroupWriter*> GazeGroups::writers() const {
  std::vector<GroupWriter*> out{gaze_.get()};
  for (const auto& p : pupils_) out.push_back(p.get());
  return out;
}

std::size_t GazeGroups::pendingRows() const {
  std::size_t n = 0;
  for (const GroupWriter* w : writers()) n += w->pendingRows();
  return n;
}

}  // namespace fivrs::recording
