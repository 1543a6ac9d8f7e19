#include "BinaryMask.h"

#include <algorithm>
#include <stdexcept>

namespace fivrs::editor {

std::size_t BinaryMask::count() const {
  return static_cast<std::size_t>(std::count(voxels_.begin(), voxels_.end(), uint8_t(1)));
}

namespace {

// The box of voxels n where pred(n) holds, scanning row by row.
template <typename Pred> VoxelBox boxWhere(const ImageGeometry& g, Pred pred) {
  VoxelBox box;
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j) {
      const std::size_t row = g.linearIndex(0, j, k);
      int first = -1, last = -1;
      for (int i = 0; i < g.dims[0]; ++i)
        if (pred(row + static_cast<std::size_t>(i))) {
          if (first < 0) first = i;
          last = i;
        }
      if (first >= 0) box.merge({{first, j, k}, {last, j, k}});
    }
  return box;
}

}  // namespace

VoxelBox BinaryMask::bounds() const {
  return boxWhere(geometry_, [&](std::size_t n) { return voxels_[n] != 0; });
}

VoxelBox padBox(const VoxelBox& box, const Index3& pad, const ImageGeometry& geometry) {
  if (box.empty()) return box;
  VoxelBox out;
  for (int a = 0; a < 3; ++a) {
    out.lo[a] = std::max(0, box.lo[a] - pad[a]);
    out.hi[a] = std::min(geometry.dims[a] - 1, box.hi[a] + pad[a]);
  }
  return out;
}

VoxelBox differenceBox(const BinaryMask& a, const BinaryMask& b) {
  if (a.size() != b.size()) throw std::invalid_argument("masks on different grids cannot be compared");
  return boxWhere(a.geometry(), [&](std::size_t n) { return a.data()[n] != b.data()[n]; });
}

}  // namespace fivrs::editor
