#include "TemperatureWriter.h"

#include <limits>

#include "CriticalDistanceWriter.h"
#include "RecordingSchema.h"

namespace fivrs::recording {

TemperatureWriter::TemperatureWriter(H5::H5File& file, const RecordingMetadata& meta, const StorageLayout& layout,
                                     const Hdf5Column* sharedTime)
    : GroupWriter(file, kTemperatureGroup) {
  const std::vector<std::string> names = CriticalDistanceWriter::structureNames(meta);
  width_ = names.size();
  link(column::kTimeStamp, *sharedTime);
  burr_ = column(column::kBurrC, H5::PredType::NATIVE_FLOAT, 0, layout.continuous);
  if (width_ > 0) structures_ = column(column::kStructureC, H5::PredType::NATIVE_FLOAT, width_, layout.continuous);
  irrigation_ = column(column::kIrrigation, H5::PredType::NATIVE_UINT8, 0, layout.continuous);
  writeStructureNames(file, kTemperatureGroup, names);
  row_.resize(width_);
}

void TemperatureWriter::add(const sim::DrillState& s) {
  burr_->add(&s.burrTemperatureC);
  const uint8_t irrigating = s.irrigation ? 1 : 0;
  irrigation_->add(&irrigating);
  if (!structures_) return;
  // A state from a simulation that tracks fewer structures reads NaN (not estimated) there.
  for (std::size_t t = 0; t < width_; ++t)
    row_[t] = t < s.criticalDistanceCount ? s.criticalTemperatureC[t] : std::numeric_limits<float>::quiet_NaN();
  structures_->add(row_.data());
}

}  // namespace fivrs::recording
