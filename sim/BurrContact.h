#pragma once
// The burr against the voxels: a god-object proxy (a sphere that never enters material it has
// not removed) and the cutting that clears the way ahead of it. Everything is in grid-frame mm
// (MaterialGrid). Partial volumes: a voxel whose centre lies at distance d from the burr centre
// is covered by the fraction clamp(0.5 - (d - r)/w, 0, 1) (w = voxel edge), so the burr may
// leave it at most 255 * (1 - cover); what exceeds that is the voxel's "excess".
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "sim/streams/Burr.h"
#include "MaterialGrid.h"
#include "SphereShell.h"

namespace fivrs::sim {

// Told about every occupancy change the cutting makes (the simulation logs, publishes, counts).
class MaterialChangeSink {
 public:
  virtual ~MaterialChangeSink() = default;
  virtual void occupancyChanged(std::size_t voxel, const Index3& ijk, uint8_t before, uint8_t after) = 0;
};

struct MoveResult {
  bool blocked = false;
  Vec3 normal{0, 0, 0};  // out of the material, when blocked
};

class BurrContact {
 public:
  // Excess (in 1/255 of a voxel) the proxy tolerates: an intact voxel stops the burr surface
  // 0.4 voxel short of its centre, inside the voxel's own half-width.
  static constexpr int kBlockTolerance = 25;

  explicit BurrContact(MaterialGrid& grid);

  void setBurr(const Burr& burr);
  const Burr& burr() const { return burr_; }
  // Each voxel costs its segment's hardness times the CT density factor (MaterialGrid::
  // densityScale) when on and the grid has one; its segment's hardness alone when off.
  void setDensityHardness(bool on) { densityScale_ = on && !grid_.densityScale().empty() ? grid_.densityScale().data() : nullptr; }
  // Critical voxels cannot be cut (virtual fixture); they stop the burr like any material.
  void setProtectCritical(bool on) {
    protectCritical_ = on;
    invalidate();
  }

  const Vec3& proxy() const { return proxy_; }
  void placeProxy(const Vec3& grid) {
    proxy_ = grid;
    invalidate();
  }
  // Occupancy was changed by someone else (undo, reset): start the cut front afresh.
  void invalidate() {
    front_.valid = false;
    hint_.valid = false;
  }

  // Cuts the material in the way of the proxy's next step towards `goal`, nearest voxels first,
  // spending up to `budgetMm3` of bone-equivalent volume (a voxel of hardness h costs h times its
  // volume). Returns the material volume removed (mm^3). Once the step is clear the proxy takes
  // it (lastCutAdvanced()).
  double cutToward(const Vec3& goal, double budgetMm3, MaterialChangeSink& sink);
  bool lastCutAdvanced() const { return advanced_; }

  // Moves the proxy towards `goal` as far as material allows, sliding along surfaces.
  MoveResult moveToward(const Vec3& goal);

  // Whether the burr at `centre`, arriving from direction `ahead` (unit; null: from anywhere),
  // would intrude into material beyond the tolerance. The normal (an unnormalised sum, when
  // asked for) points out of the material.
  bool blockedAt(const Vec3& centre, const Vec3* ahead, Vec3* normal) const;

  // Largest step the proxy takes at once (half the smallest voxel edge).
  double stepMm() const { return step_; }

 private:
  // Where the shell sits for a centre: its nearest voxel and the centre's offset from it.
  struct Placement {
    Index3 base{0, 0, 0};
    int64_t linear = 0;
    float rx = 0, ry = 0, rz = 0;  // base voxel centre minus the sphere centre, mm
    bool inside = false;           // the whole shell is inside the volume: no bounds checks
    bool empty = false;            // no solid voxel anywhere near: nothing to visit
  };
  // The step being cut: a resumable walk over the shell at the step's end, nearest first. The
  // cut of one step takes many ticks; each tick resumes where the budget ran out, so no tick
  // walks more than its share.
  struct CutFront {
    bool valid = false;
    Vec3 centre{0, 0, 0};
    Vec3 dir{0, 0, 0};
    Placement at;
    std::size_t cursor = 0;
    int protectedExcess = 0;  // largest excess of critical voxels the fixture keeps
  };
  // What the cut knows about the step it has not finished: moveToward() need not look again.
  struct BlockHint {
    bool valid = false;
    Vec3 centre{0, 0, 0};
    Vec3 normal{0, 0, 0};
  };

  Placement place(const Vec3& centre) const;
  bool aheadOf(const ShellOffset& o, const Vec3* dir) const {
    return !dir || o.x * float((*dir)[0]) + o.y * float((*dir)[1]) + o.z * float((*dir)[2]) >= -slack_;
  }
  int allowedAt(float d) const {
    float t = (d - float(radius_)) * rampInv_ + 0.5f;
    t = t < 0.f ? 0.f : (t > 1.f ? 1.f : t);
    return int(t * 255.f + 0.5f);
  }

  MaterialGrid& grid_;
  const uint8_t* densityScale_ = nullptr;
  Burr burr_;
  double radius_ = 2.0;
  float rampInv_ = 1.0f;
  float outer2_ = 0.0f;  // beyond this squared distance a voxel is not covered at all
  double step_ = 0.05;
  float slack_ = 0.1f;   // how far behind the step's half-space a voxel can still be met
  double reuseMm_ = 0.01;  // a step ending this close to the front's centre continues that front
  const SphereShell& shellFor(double radiusMm);
  std::vector<std::pair<double, std::unique_ptr<SphereShell>>> shells_;  // by burr radius
  const SphereShell* shell_ = nullptr;  // the mounted burr's, one of shells_
  bool protectCritical_ = false;
  std::vector<uint8_t> criticalCode_;  // per segment code: 1 when critical
  Vec3 proxy_{0, 0, 0};
  CutFront front_;
  BlockHint hint_;
  double budgetCarry_ = 0.0;  // less than one removable unit left from the last tick
  bool advanced_ = false;
};

}  // namespace fivrs::sim
