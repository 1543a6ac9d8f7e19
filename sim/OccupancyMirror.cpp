#include "OccupancyMirror.h"

namespace fivrs::sim {

VoxelBox applyOccupancyChanges(Volume& occupancy, const OccupancyChange* changes, std::size_t count) {
  VoxelBox box;
  uint8_t* data = occupancy.data<uint8_t>();
  if (!data || count == 0) return box;
  const ImageGeometry& g = occupancy.geometry();
  const std::size_t nx = std::size_t(g.dims[0]), nxy = nx * std::size_t(g.dims[1]), n = g.voxelCount();
  Index3 lo{g.dims[0], g.dims[1], g.dims[2]}, hi{-1, -1, -1};
  for (std::size_t c = 0; c < count; ++c) {
    const std::size_t v = changes[c].voxel;
    if (v >= n) continue;  // not on this grid: nothing to show
    data[v] = changes[c].occupancy;
    const int i = int(v % nx), j = int((v / nx) % std::size_t(g.dims[1])), k = int(v / nxy);
    lo = {std::min(lo[0], i), std::min(lo[1], j), std::min(lo[2], k)};
    hi = {std::max(hi[0], i), std::max(hi[1], j), std::max(hi[2], k)};
  }
  if (hi[0] >= 0) box = {lo, hi};
  return box;
}

}  // namespace fivrs::sim
