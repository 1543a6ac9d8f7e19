#pragma once
// One segment as the effects see it: a 0/1 voxel mask on the segmentation's grid. The effects
// never see label layers or other segments; SegmentMasks turns masks into layer edits with the
// masking rules, so a layer's label structure is handled in one place.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/ImageGeometry.h"

namespace fivrs::editor {

class BinaryMask {
 public:
  BinaryMask() = default;
  explicit BinaryMask(const ImageGeometry& geometry) : geometry_(geometry), voxels_(geometry.voxelCount(), 0) {}

  const ImageGeometry& geometry() const { return geometry_; }
  std::size_t size() const { return voxels_.size(); }
  uint8_t* data() { return voxels_.data(); }
  const uint8_t* data() const { return voxels_.data(); }

  bool at(std::size_t n) const { return voxels_[n] != 0; }
  bool at(int i, int j, int k) const { return voxels_[geometry_.linearIndex(i, j, k)] != 0; }
  void set(std::size_t n, bool on) { voxels_[n] = on ? 1 : 0; }
  void set(int i, int j, int k, bool on) { set(geometry_.linearIndex(i, j, k), on); }

  std::size_t count() const;
  double volumeMm3() const { return static_cast<double>(count()) * geometry_.voxelVolumeMm3(); }
  // Smallest box holding every set voxel (empty when none is set).
  VoxelBox bounds() const;

  bool operator==(const BinaryMask& o) const { return geometry_.dims == o.geometry_.dims && voxels_ == o.voxels_; }
  bool operator!=(const BinaryMask& o) const { return !(*this == o); }

 private:
  ImageGeometry geometry_;
  std::vector<uint8_t> voxels_;  // 0 or 1, i fastest
};

// The box grown by `pad` voxels per axis, clipped to the grid (empty stays empty).
VoxelBox padBox(const VoxelBox& box, const Index3& pad, const ImageGeometry& geometry);
// The box of voxels where two masks differ (empty when they are equal).
VoxelBox differenceBox(const BinaryMask& a, const BinaryMask& b);

}  // namespace fivrs::editor
