#include "MaterialGrid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fivrs::sim {

MaterialGrid::MaterialGrid(const Dataset& dataset) : geometry_(dataset.geometry()) {
  if (!dataset.segmentation || dataset.segmentation->segments().empty())
    throw std::invalid_argument(
        "there is nothing to drill: the data set has no segmentation (open a seg.nrrd or FIVRS "
        "label stack, or the demo anatomy)");
  const Segmentation& seg = *dataset.segmentation;
  if (seg.segments().size() > 254)
    throw std::invalid_argument("the segmentation has more than 254 segments; drilling supports up to 254");
  voxelVolume_ = geometry_.voxelVolumeMm3();
  rampWidth_ = std::cbrt(voxelVolume_);

  for (const Segment& s : seg.segments()) {
    SegmentMaterial m;
    m.name = s.name;
    m.labelValue = s.labelValue;
    m.layer = s.layer;
    m.critical = s.critical;
    m.material = s.material;
    // Readers set it from the segment's material (core/Segment.h), files and the user may change
    // it; a hardness that is not positive would make removal free, so it falls back to the
    // material's.
    m.hardness = s.hardness > 0.0 && std::isfinite(s.hardness) ? s.hardness : defaultHardness(s.material);
    segments_.push_back(m);
  }

  const std::size_t n = geometry_.voxelCount();
  codes_.assign(n, kNoSegment);
  // Label value -> segment code, per layer. Earlier layers win where segments overlap.
  for (int layer = seg.layerCount() - 1; layer >= 0; --layer) {
    uint8_t codeOf[256] = {0};
    for (std::size_t s = 0; s < segments_.size(); ++s)
      if (segments_[s].layer == layer && segments_[s].labelValue > 0 && segments_[s].labelValue < 256)
        codeOf[segments_[s].labelValue] = static_cast<uint8_t>(s + 1);
    const uint8_t* labels = seg.layer(layer).data<uint8_t>();
    for (std::size_t v = 0; v < n; ++v)
      if (labels[v] && codeOf[labels[v]]) codes_[v] = codeOf[labels[v]];
  }

  occupancy_.assign(n, 0);
  const uint8_t* previous = nullptr;
  if (dataset.occupancy && dataset.occupancy->geometry().dims == geometry_.dims &&
      dataset.occupancy->scalarType() == ScalarType::UInt8)
    previous = dataset.occupancy->data<uint8_t>();
  for (std::size_t v = 0; v < n; ++v)
    if (codes_[v]) occupancy_[v] = previous ? previous[v] : kFull;
  initial_ = occupancy_;

  for (int a = 0; a < 3; ++a) brickDims_[a] = (geometry_.dims[a] + kBrick - 1) / kBrick;
  brickSolid_.assign(std::size_t(brickDims_[0]) * brickDims_[1] * brickDims_[2], 0);
  for (std::size_t v = 0; v < n; ++v)
    if (occupancy_[v] >= kSolidThreshold) ++brickSolid_[brickOf(indexOf(v))];
}

Index3 MaterialGrid::indexOf(std::size_t voxel) const {
  const std::size_t nx = geometry_.dims[0], ny = geometry_.dims[1];
  return {int(voxel % nx), int((voxel / nx) % ny), int(voxel / (nx * ny))};
}

bool MaterialGrid::setOccupancy(std::size_t voxel, const Index3& ijk, uint8_t value) {
  const bool wasSolid = occupancy_[voxel] >= kSolidThreshold;
  const bool isSolid = value >= kSolidThreshold;
  occupancy_[voxel] = value;
  if (wasSolid == isSolid) return false;
  uint16_t& count = brickSolid_[brickOf(ijk)];
  count = static_cast<uint16_t>(isSolid ? count + 1 : count - 1);
  return true;
}

std::vector<uint8_t> MaterialGrid::removedMask(const uint8_t* occupancy) const {
  std::vector<uint8_t> removed(voxelCount(), 0);
  for (std::size_t v = 0; v < removed.size(); ++v) removed[v] = codes_[v] && occupancy[v] < kSolidThreshold;
  return removed;
}

bool MaterialGrid::brickBoxEmpty(const Index3& lo, const Index3& hi) const {
  Index3 blo, bhi;
  for (int a = 0; a < 3; ++a) {
    const int l = std::max(lo[a], 0), h = std::min(hi[a], geometry_.dims[a] - 1);
    if (l > h) return true;  // entirely outside the volume: no material there
    blo[a] = l / kBrick;
    bhi[a] = h / kBrick;
  }
  for (int bk = blo[2]; bk <= bhi[2]; ++bk)
    for (int bj = blo[1]; bj <= bhi[1]; ++bj) {
      const uint16_t* row = &brickSolid_[(std::size_t(bk) * brickDims_[1] + bj) * brickDims_[0]];
      for (int bi = blo[0]; bi <= bhi[0]; ++bi)
        if (row[bi]) return false;
    }
  return true;
}

Vec3 MaterialGrid::lpsToGrid(const Vec3& lps) const {
  const Vec3 ijk = geometry_.physicalToIndex(lps);
  return {ijk[0] * geometry_.spacing[0], ijk[1] * geometry_.spacing[1], ijk[2] * geometry_.spacing[2]};
}

Vec3 MaterialGrid::gridToLps(const Vec3& g) const {
  return geometry_.indexToPhysical(
      {g[0] / geometry_.spacing[0], g[1] / geometry_.spacing[1], g[2] / geometry_.spacing[2]});
}

Vec3 MaterialGrid::gridVectorToLps(const Vec3& v) const {
  const auto& d = geometry_.direction;
  return {d[0] * v[0] + d[1] * v[1] + d[2] * v[2], d[3] * v[0] + d[4] * v[1] + d[5] * v[2],
          d[6] * v[0] + d[7] * v[1] + d[8] * v[2]};
}

Vec3 MaterialGrid::lpsVectorToGrid(const Vec3& v) const {
  const Vec3 a = lpsToGrid(geometry_.origin);
  const Vec3 b = lpsToGrid({geometry_.origin[0] + v[0], geometry_.origin[1] + v[1], geometry_.origin[2] + v[2]});
  return {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
}

}  // namespace fivrs::sim
