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
  void setProtectCritical(bool on) {
    protectCritical_ = on;
    invalidate();
  }

  const Vec3& proxy() const { return proxy_; }
  void placeProxy(const Vec3& grid) {
    proxy_ = grid;
    invalidate();
  }
  // Occupancy was changed by someone else (undo, reset): forget what was gathered.
  void invalidate() {
    front_.valid = false;
    hint_.valid = false;
  }

  // Cuts material in the way of the proxy's next step towards `goal`, nearest voxels first,
  // spending up to `budgetMm3` of bone-equivalent volume (a voxel of hardness h costs h times its
  // volume). Returns the material volume removed (mm^3). If the step is then clear the proxy
  // takes it.
  double cutToward(const Vec3& goal, double budgetMm3, MaterialChangeSink& sink);

  // Moves the proxy towards `goal` as far as material allows, sliding along surfaces.
  MoveResult moveToward(const Vec3& goal);

  // Whether the burr at `centre`, arriving from direction `ahead` (unit; null: from anywhere),
  // would intrude into material beyond the tolerance. The normal (an unnormalised sum, when
  // asked for) points out of the material.
  bool blockedAt(const Vec3& centre, const Vec3* ahead, Vec3* normal) const;

  // Largest step the proxy takes at once (half the smallest voxel edge).
  double stepMm() const { return step_; }

 private:
  struct Candidate {
    std::size_t voxel;
    float distance;
    float x, y, z;   // voxel centre minus the cut centre, mm
    int16_t excess;  // what is still to cut, 1/255 voxel
  };
  // The material in the way of the next step, sorted nearest first, kept while the burr pushes
  // at the same spot: cutting it takes many ticks, and re-gathering it every tick would be most
  // of a tick's cost. Only this class changes occupancy between ticks (undo and reset call
  // invalidate()), so the remaining excesses stay exact.
  struct CutFront {
    bool valid = false;
    Vec3 centre{0, 0, 0};
    std::size_t next = 0;      // first candidate not yet cut away
    std::size_t sorted = 0;    // candidates [0, sorted) are in order
    std::size_t blocking = 0;  // candidates still above the block tolerance
    int protectedExcess = 0;   // largest excess of critical voxels the fixture keeps
    Vec3 protectedNormal{0, 0, 0};
  };
  // What the last cut learned about the step it could not yet take: moveToward() need not look again.
  struct BlockHint {
    bool valid = false;
    Vec3 centre{0, 0, 0};
    Vec3 normal{0, 0, 0};
  };
  void gatherFront(const Vec3& centre, const Vec3& dir, double budget);
  // Calls visit(voxel, x, y, z, occupancy) for the material voxels of the shell around `centre`
  // (x, y, z: voxel centre minus `centre`, mm) that can lie ahead of `ahead`; stops when visit
  // returns true.
  template <typename Visit> void visitShell(const Vec3& centre, const Vec3* ahead, Visit&& visit) const;
  void sortNearest(std::size_t begin, std::size_t count);
  int allowedAt(float d) const {
    float t = (d - float(radius_)) * rampInv_ + 0.5f;
    t = t < 0.f ? 0.f : (t > 1.f ? 1.f : t);
    return int(t * 255.f + 0.5f);
  }

  MaterialGrid& grid_;
  Burr burr_;
  double radius_ = 2.0;
  float rampInv_ = 1.0f;
  float outer2_ = 0.0f;  // beyond this squared distance a voxel is not covered at all
  double step_ = 0.05;
  SphereShell shell_;
  bool protectCritical_ = false;
  std::vector<uint8_t> criticalCode_;  // per segment code: 1 when critical
  double minHardness_ = 1.0;
  Vec3 proxy_{0, 0, 0};
  std::vector<Candidate> scratch_;  // the cut front's candidates (no allocation once warm)
  CutFront front_;
  BlockHint hint_;
  double reuseMm_ = 0.01;           // a cut centre this close to the front's reuses it
  double budgetCarry_ = 0.0;        // less than one removable unit left from the last tick
};

}  // namespace fivrs::sim
