#pragma once
// The drill shaft behind the burr, as a row of spheres along the drill axis. It never cuts:
// where a sphere overlaps material it pushes back (penalty force along the overlap's normal,
// proportional to depth), and the resulting torque about the burr centre is reported too.
#include <vector>

#include "DrillParameters.h"
#include "MaterialGrid.h"

namespace fivrs::sim {

struct ShaftContact {
  Vec3 force{0, 0, 0};   // N, grid frame
  Vec3 torque{0, 0, 0};  // N*m about the burr centre, grid frame
  int spheresInContact = 0;
  double maxDepthMm = 0.0;
};

class ShaftCollision {
 public:
  ShaftCollision(const MaterialGrid& grid, const DrillParameters& params);
  void setParameters(const DrillParameters& params);

  // burrCentre and axis (unit, towards the handle) in grid-frame mm.
  ShaftContact evaluate(const Vec3& burrCentre, const Vec3& axis, double burrRadiusMm) const;

 private:
  const MaterialGrid& grid_;
  DrillParameters params_;
  struct Offset {
    int di, dj, dk;
    double x, y, z;
  };
  std::vector<Offset> ball_;  // voxel offsets within the shaft radius (+ half a voxel)
};

}  // namespace fivrs::sim
