#pragma once
// The anatomy as the drill sees it: per voxel how much material is left (uint8, 255 = intact)
// and which segment it belongs to, plus per-segment hardness and critical flags. Positions are
// handled in the "grid frame": millimetres along the index axes (i*sx, j*sy, k*sz), so distances
// are physical for any spacing, and the direction matrix only matters at the boundary (LPS in,
// forces out).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/Dataset.h"
#include "core/ImageGeometry.h"

namespace fivrs::sim {

struct SegmentMaterial {
  std::string name;
  int labelValue = 0;
  int layer = 0;
  TissueMaterial material = TissueMaterial::Bone;
  double hardness = 1.0;  // removal cost relative to cortical bone: the segment's own
  bool critical = false;
};

class MaterialGrid {
 public:
  static constexpr uint8_t kNoSegment = 0;   // air
  static constexpr uint8_t kFull = 255;
  static constexpr uint8_t kSolidThreshold = 128;  // at or above: the voxel is material
  static constexpr int kBrick = 8;                 // brick edge for the coarse solid counts

  // Material = voxels carrying a segment's label. Throws std::invalid_argument when the dataset
  // has no segmentation (there is nothing to drill) or more than 254 segments.
  explicit MaterialGrid(const Dataset& dataset);

  const ImageGeometry& geometry() const { return geometry_; }
  const Index3& dims() const { return geometry_.dims; }
  const Vec3& spacing() const { return geometry_.spacing; }
  double voxelVolumeMm3() const { return voxelVolume_; }
  // Width of the partial-volume ramp: the edge of a cube of one voxel's volume.
  double rampWidthMm() const { return rampWidth_; }

  uint8_t* occupancy() { return occupancy_.data(); }
  const uint8_t* occupancy() const { return occupancy_.data(); }
  // Segment index + 1 per voxel (0 = air).
  const uint8_t* segmentCodes() const { return codes_.data(); }
  const std::vector<SegmentMaterial>& segments() const { return segments_; }
  std::vector<SegmentMaterial>& segments() { return segments_; }
  std::size_t voxelCount() const { return occupancy_.size(); }

  // The one rule for what drilling removed: 1 where a voxel belongs to a segment and `occupancy`
  // (this grid's, or a displayed copy of it) holds less than half of it (kSolidThreshold), as
  // FIVRS counted. Voxels removed before the session (a loaded drilled state) count too.
  std::vector<uint8_t> removedMask(const uint8_t* occupancy) const;

  // Per voxel, the factor on its segment's hardness from the CT's density, in
  // 1/kDensityScaleOne (BoneDensity.h); empty when no CT lies under the anatomy.
  void setDensityScale(std::vector<uint8_t> scale) { densityScale_ = std::move(scale); }
  const std::vector<uint8_t>& densityScale() const { return densityScale_; }

  // The occupancy the anatomy started with (255 on material, or a loaded drilled state).
  const std::vector<uint8_t>& initialOccupancy() const { return initial_; }

  // Coarse counts of solid voxels per brick, kept up to date by setOccupancy().
  bool brickBoxEmpty(const Index3& lo, const Index3& hi) const;

  // Writes a voxel's new occupancy and keeps the brick counts; returns true when the voxel
  // crossed the solid threshold (removed or restored).
  bool setOccupancy(std::size_t voxel, uint8_t value) { return setOccupancy(voxel, indexOf(voxel), value); }
  // The same when the caller knows the voxel's i, j, k (the haptic path: no divisions).
  bool setOccupancy(std::size_t voxel, const Index3& ijk, uint8_t value);

  Vec3 lpsToGrid(const Vec3& lps) const;
  Vec3 gridToLps(const Vec3& grid) const;
  Vec3 gridVectorToLps(const Vec3& v) const;
  Vec3 lpsVectorToGrid(const Vec3& v) const;

  Index3 indexOf(std::size_t voxel) const;

 private:
  std::size_t brickOf(const Index3& ijk) const {
    return (std::size_t(ijk[2] / kBrick) * brickDims_[1] + ijk[1] / kBrick) * brickDims_[0] + ijk[0] / kBrick;
  }
  ImageGeometry geometry_;
  double voxelVolume_ = 1.0;
  double rampWidth_ = 1.0;
  std::vector<uint8_t> occupancy_;
  std::vector<uint8_t> initial_;
  std::vector<uint8_t> densityScale_;
  std::vector<uint8_t> codes_;
  std::vector<SegmentMaterial> segments_;
  Index3 brickDims_{0, 0, 0};
  std::vector<uint16_t> brickSolid_;
};

}  // namespace fivrs::sim
