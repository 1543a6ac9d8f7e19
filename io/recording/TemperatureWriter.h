#pragma once
// temperature: per drill state (the pose rate), the heat estimate (sim/ThermalModel.h):
// time_stamp (a link to the poses' times), burr_c (P) float32 °C at the burr, structure_c (P,S)
// float32 °C at each critical segment's hottest cell (the structures of critical_distance, named
// in the same `segments` attribute) and irrigation (P) uint8. An anatomy with no critical segment
// gets no structure_c.
#include <vector>

#include "GroupWriters.h"
#include "RecordingMetadata.h"

namespace fivrs::recording {

class TemperatureWriter : public GroupWriter {
 public:
  TemperatureWriter(H5::H5File& file, const RecordingMetadata& meta, const StorageLayout& layout,
                    const Hdf5Column* sharedTime);
  void add(const sim::DrillState& s);

 private:
  std::size_t width_;
  Hdf5Column* burr_ = nullptr;
  Hdf5Column* structures_ = nullptr;
  Hdf5Column* irrigation_ = nullptr;
  std::vector<float> row_;
};

}  // namespace fivrs::recording
