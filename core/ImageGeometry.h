#pragma once
// The sampling grid of a volume in patient LPS millimetres, as DICOM and 3D Slicer define it.
#include <array>
#include <cstddef>
#include <cstdint>

namespace fivrs {

using Vec3 = std::array<double, 3>;
using Index3 = std::array<int, 3>;

// A box of voxel indices, [lo, hi] inclusive on each axis; empty when any lo > hi.
struct VoxelBox {
  Index3 lo{0, 0, 0};
  Index3 hi{-1, -1, -1};
  bool empty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
  std::size_t voxelCount() const {
    return empty() ? 0 : std::size_t(hi[0] - lo[0] + 1) * std::size_t(hi[1] - lo[1] + 1) * std::size_t(hi[2] - lo[2] + 1);
  }
  // Grows to include another box.
  void merge(const VoxelBox& o) {
    if (o.empty()) return;
    if (empty()) { *this = o; return; }
    for (int a = 0; a < 3; ++a) {
      lo[a] = lo[a] < o.lo[a] ? lo[a] : o.lo[a];
      hi[a] = hi[a] > o.hi[a] ? hi[a] : o.hi[a];
    }
  }
  bool operator==(const VoxelBox& o) const { return lo == o.lo && hi == o.hi; }
};

struct ImageGeometry {
  Index3 dims{0, 0, 0};
  Vec3 spacing{1.0, 1.0, 1.0};
  Vec3 origin{0.0, 0.0, 0.0};
  // Row-major 3x3; column c is the LPS direction of index axis c.
  std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};

  std::size_t voxelCount() const {
    return static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) *
           static_cast<std::size_t>(dims[2]);
  }
  std::size_t linearIndex(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(dims[1]) +
            static_cast<std::size_t>(j)) * static_cast<std::size_t>(dims[0]) +
           static_cast<std::size_t>(i);
  }
  bool contains(const Index3& ijk) const {
    return ijk[0] >= 0 && ijk[1] >= 0 && ijk[2] >= 0 && ijk[0] < dims[0] && ijk[1] < dims[1] &&
           ijk[2] < dims[2];
  }
  double voxelVolumeMm3() const { return spacing[0] * spacing[1] * spacing[2]; }

  // Continuous index (i, j, k) -> LPS mm.
  Vec3 indexToPhysical(const Vec3& ijk) const;
  // LPS mm -> continuous index; exact inverse for orthonormal directions.
  Vec3 physicalToIndex(const Vec3& lps) const;
  // Nearest voxel index of an LPS point (may lie outside dims).
  Index3 physicalToNearestIndex(const Vec3& lps) const;
  // Centre of the volume in LPS mm.
  Vec3 center() const;

  bool sameGrid(const ImageGeometry& other, double tolerance = 1e-4) const;
  VoxelBox wholeBox() const { return {{0, 0, 0}, {dims[0] - 1, dims[1] - 1, dims[2] - 1}}; }
};

}  // namespace fivrs
