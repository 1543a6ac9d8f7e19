#pragma once
// How close the burr is to each critical structure, every tick, without a distance field over
// the whole volume: critical voxels are listed per 8^3 brick once, and a query walks only the
// bricks within reach of the burr (a few hundred voxels near a nerve, none elsewhere).
#include <cstdint>
#include <vector>

#include "MaterialGrid.h"

namespace fivrs::sim {

class CriticalProximity {
 public:
  explicit CriticalProximity(const MaterialGrid& grid);

  // Fills `distanceBySegment` (size segments(), burr surface to the nearest critical voxel centre
  // of that segment, mm) for the critical segments within `reachMm` of the burr surface; the
  // others get +inf. Returns the nearest segment index, or -1.
  int query(const Vec3& burrCentre, double burrRadiusMm, double reachMm,
            std::vector<double>& distanceBySegment) const;

  bool empty() const { return voxels_.empty(); }

 private:
  const MaterialGrid& grid_;
  Index3 brickDims_{0, 0, 0};
  std::vector<uint32_t> brickStart_;  // CSR: voxels of brick b are voxels_[brickStart_[b] .. brickStart_[b+1])
  std::vector<uint32_t> voxels_;
};

}  // namespace fivrs::sim
