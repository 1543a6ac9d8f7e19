#pragma once
// A recording's voxel removals and undo/reset restorations as one ordered list of occupancy
// writes that can be walked both ways. Moving the replay time only writes the voxels whose
// events lie between the old and the new time, so scrubbing a long session never recomputes
// the whole volume (ReplayCarving's removedMaskAt does, and stays the reference it must equal).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/ImageGeometry.h"
#include "io/recording/Recording.h"

namespace fivrs {

class ReplayCarver {
 public:
  ReplayCarver() = default;
  // Orders the writes as removedMaskAt does: removal n after every restoration with
  // removalsBefore <= n. Throws std::runtime_error when the recording's grid is not `geometry`.
  ReplayCarver(const recording::Recording& recording, const ImageGeometry& geometry);

  std::size_t size() const { return ops_.size(); }
  // How many writes are applied now.
  std::size_t position() const { return position_; }
  // How many writes happened by `time` (seconds, inclusive).
  std::size_t positionAt(double time) const;
  // Removed voxels in the occupancy now (applied removals minus applied restorations that
  // gave one back), for the info line.
  std::size_t removedNow() const { return removedNow_; }

  // Applies or undoes writes until `position` are applied, on `occupancy` (uint8 on the
  // geometry, 255 everywhere when position() is 0). Returns the box of the voxels written.
  VoxelBox seek(std::size_t position, uint8_t* occupancy);
  VoxelBox seekTime(double time, uint8_t* occupancy) { return seek(positionAt(time), occupancy); }

 private:
  struct Op {
    uint32_t voxel = 0;   // linear index on the grid (OccupancyChange's width)
    uint8_t value = 0;    // written when going forward: 0 removal, 255 restoration
    uint8_t before = 0;   // what it overwrote, written back when going backward
  };
  void grow(VoxelBox& box, uint32_t voxel) const;

  Index3 dims_{0, 0, 0};
  std::vector<Op> ops_;
  // Each write's time, made non-decreasing (running maximum) so positionAt is a binary search
  // and equals "up to the first write after `time`", removedMaskAt's rule.
  std::vector<double> times_;
  std::size_t position_ = 0;
  std::size_t removedNow_ = 0;
};

}  // namespace fivrs
