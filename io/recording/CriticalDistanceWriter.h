#pragma once
// critical_distance: per drill state (the pose rate), the burr surface's distance to each critical
// segment: time_stamp (a link to the poses' times) and distance_mm (P,S) float32, with the
// structures' names in the group's attribute `segments` (the critical segments of
// /metadata/segments in table order, at most DrillState::kMaxCriticalDistances). An anatomy with no
// critical segment gets the group with an empty `segments` and no distance_mm.
#include <string>
#include <vector>

#include "GroupWriters.h"
#include "RecordingMetadata.h"

namespace fivrs::recording {

// The group's `segments` attribute: a 1-D array of fixed-length UTF-8 strings (h5py reads it as
// an array of bytes/str), a null dataspace when there are none.
void writeStructureNames(H5::H5File& file, const char* groupPath, const std::vector<std::string>& names);

class CriticalDistanceWriter : public GroupWriter {
 public:
  CriticalDistanceWriter(H5::H5File& file, const RecordingMetadata& meta, const StorageLayout& layout,
                         const Hdf5Column* sharedTime);
  void add(const sim::DrillState& s);

  // The names written to `segments`, in column order.
  static std::vector<std::string> structureNames(const RecordingMetadata& meta);

 private:
  std::size_t width_;
  Hdf5Column* distance_ = nullptr;
  std::vector<float> row_;
};

}  // namespace fivrs::recording
