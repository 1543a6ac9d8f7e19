#pragma once
// The burr against the voxels: a god-object proxy (a sphere that never enters material it has
// not removed) and the cutting that clears the way ahead of it. Everything is in grid-frame mm
// (MaterialGrid). Partial volumes: a voxel whose centre lies at distance d from the burr centre
// is covered by the fraction clamp(0.5 - (d - r)/w, 0, 1) (w = voxel edge), so the burr may
// leave it at most 255 * (1 - cover); what exceeds that is the voxel's "intrusion".
#include <cstdint>
#include <vector>

#include "Burr.h"
#include "DrillParameters.h"
#include "MaterialGrid.h"
#include "SphereShell.h"

namespace fivrs::sim {

// Told about every occupancy change the cutting makes (the simulation logs, publishes, counts).
class MaterialChangeSink {
 public:
  virtual ~MaterialChangeSink() = default;
  virtual void occupancyChanged(std::size_t voxel, uint8_t before, uint8_t after) = 0;
};

struct MoveResult {
  bool blocked = false;
  Vec3 normal{0, 0, 0};  // out of the material, when blocked
};

class BurrContact {
 public:
  // Intrusion (in 1/255 of a voxel) the proxy tolerates: an intact voxel stops the burr surface
  // 0.4 voxel short of its centre, inside the voxel's own half-width.
  static constexpr int kBlockTolerance = 25;

  explicit BurrContact(MaterialGrid& grid);

  void setBurr(const Burr& burr);
  const Burr& burr() const { return burr_; }
  // Critical voxels cannot be cut (virtual fixture); they stop the burr like any material.
  void setProtectCritical(bool on) { protectCritical_ = on; }

  const Vec3& proxy() const { return proxy_; }
  void placeProxy(const Vec3& grid) { proxy_ = grid; }

  // Cuts material in the way of the proxy's next step towards `goal`, nearest voxels first,
  // spending up to `budgetMm3` of bone-equivalent volume (a voxel of hardness h costs h times its
  // volume). Returns the material volume removed (mm^3). If the step is then clear the proxy
  // takes it.
  double cutToward(const Vec3& goal, double budgetMm3, MaterialChangeSink& sink);

  // Moves the proxy towards `goal` as far as material allows, sliding along surfaces.
  MoveResult moveToward(const Vec3& goal);

  // Whether the burr at `centre` would intrude into material beyond the tolerance; the normal
  // (unnormalised sum) points out of the material.
  bool blockedAt(const Vec3& centre, Vec3* normal) const;

  // Largest step the proxy takes at once (half the smallest voxel edge).
  double stepMm() const { return step_; }

 private:
  struct Candidate {
    std::size_t voxel;
    float distance;
    int16_t excess;
  };
  template <typename Visit> void visitShell(const Vec3& centre, Visit&& visit) const;
  int allowedAt(float distance) const;

  MaterialGrid& grid_;
  Burr burr_;
  double radius_ = 2.0;
  float rampInv_ = 1.0f;
  float outer2_ = 0.0f;  // beyond this squared distance a voxel is not covered at all
  double step_ = 0.05;
  SphereShell shell_;
  bool protectCritical_ = false;
  std::vector<uint8_t> criticalCode_;  // per segment code: 1 when critical
  Vec3 proxy_{0, 0, 0};
  std::vector<Candidate> scratch_;  // reused every tick (no allocation once warm)
  double budgetCarry_ = 0.0;        // less than one removable unit left from the last tick
};

}  // namespace fivrs::sim
