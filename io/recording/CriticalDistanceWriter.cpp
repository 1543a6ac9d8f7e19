#include "CriticalDistanceWriter.h"

#include <algorithm>
#include <limits>

#include "Hdf5Util.h"
#include "RecordingSchema.h"

namespace fivrs::recording {

std::vector<std::string> CriticalDistanceWriter::structureNames(const RecordingMetadata& meta) {
  std::vector<std::string> names;
  for (const SegmentInfo& s : meta.segments)
    if (s.critical && names.size() < sim::DrillState::kMaxCriticalDistances) names.push_back(s.name);
  return names;
}

void writeStructureNames(H5::H5File& file, const char* groupPath, const std::vector<std::string>& names) {
  H5::Group group = file.openGroup(groupPath);
  std::size_t bytes = 1;
  for (const std::string& n : names) bytes = std::max(bytes, n.size() + 1);
  const H5::StrType type = fixedStringType(bytes);
  std::vector<char> data(std::max<std::size_t>(names.size(), 1) * bytes, '\0');
  for (std::size_t i = 0; i < names.size(); ++i) copyFixed(&data[i * bytes], bytes, names[i]);
  const hsize_t count = names.size();
  const H5::DataSpace space = names.empty() ? H5::DataSpace(H5S_NULL) : H5::DataSpace(1, &count);
  H5::Attribute attribute = group.createAttribute(kCriticalDistanceSegmentsAttribute, type, space);
  if (!names.empty()) attribute.write(type, data.data());
}

CriticalDistanceWriter::CriticalDistanceWriter(H5::H5File& file, const RecordingMetadata& meta,
                                               const StorageLayout& layout, const Hdf5Column* sharedTime)
    : GroupWriter(file, kCriticalDistanceGroup), width_(structureNames(meta).size()) {
  link(column::kTimeStamp, *sharedTime);
  if (width_ > 0) distance_ = column(column::kDistanceMm, H5::PredType::NATIVE_FLOAT, width_, layout.continuous);
  writeStructureNames(file, kCriticalDistanceGroup, structureNames(meta));
  row_.resize(width_);
}

void CriticalDistanceWriter::add(const sim::DrillState& s) {
  if (!distance_) return;
  // A state from a simulation that tracks fewer structures (none yet known) reads +inf there.
  for (std::size_t t = 0; t < width_; ++t)
    row_[t] = t < s.criticalDistanceCount ? s.criticalDistanceMm[t] : std::numeric_limits<float>::infinity();
  distance_->add(row_.data());
}

}  // namespace fivrs::recording
