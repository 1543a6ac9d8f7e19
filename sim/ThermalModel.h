#pragma once
// Heat at the burr: an estimate of the temperature the drilling raises in the bone around the
// cavity, and the warning when a critical structure (the facial nerve above all) stays hot.
//
// The model, on a coarse grid of cells about 1 mm across (whole voxels, so each cell knows its
// voxels), holding the rise above body temperature (37 °C):
//   - heat in: friction power P = heatPerNewtonW * cutting force * drill speed while the burr
//     spins in contact, halved under irrigation (less friction, the saline carries some away),
//     spread over the cells within the burr radius + 1 mm of its centre;
//   - conduction: dT/dt = alpha * laplacian(T), alpha = 0.3 mm^2/s (bone, about 0.2..0.5);
//     volumetric heat capacity 2.3 J/(cm^3 K) (bone: 1.9 g/cm^3, 1.2 J/(g K));
//   - irrigation cools the cells within 2 mm of the burr surface towards body temperature with a
//     0.5 s time constant; perfusion and the air cool everything with a 60 s one.
// With the defaults a 4 mm burr pushed with 1 N at full speed (advancing about 1 mm/s with a
// diamond burr) heats the bone at the burr to about 54 °C within 5 s dry (published dry-drilling
// measurements in temporal bone: rises of tens of degrees) and to about 40 °C under irrigation
// (tests/sim/test_thermal_model.cpp). The warning: a critical structure at or above
// warningC (45 °C: nerve injury is reported from 43..45 °C; bone necrosis from 47 °C held for a
// minute, Eriksson and Albrektsson 1983) for warningHoldS (1 s), until it cools below warningC
// minus 0.5 °C.
//
// Updated every 50 ms of simulation time over the box of cells that are warm (above 0.01 °C) or
// near the burr, so its cost follows where the drilling has been, not the anatomy's size; at the
// haptic rate each tick does a fiftieth of that step (fivrs-bench thermal_tick_p99_us_512).
#include <cstdint>
#include <vector>

#include "MaterialGrid.h"
#include "ThermalParameters.h"

namespace fivrs::sim {

class ThermalModel {
 public:
  // Critical segments are the grid's, in table order; the first `maxStructures` are tracked.
  explicit ThermalModel(const MaterialGrid& grid, const ThermalParameters& params = {}, std::size_t maxStructures = 16);

  // Advances by dt seconds (the haptic tick; the model steps every stepS). burrGrid: the burr
  // centre in grid mm. heating: the burr spins in contact.
  void advance(double dt, const Vec3& burrGrid, double radiusMm, double cuttingForceN, double speed, bool irrigation);

  // °C at the burr (the hottest cell it touches) and per tracked critical structure (its hottest
  // cell; body temperature when cold).
  double burrC() const { return params_.bodyC + burrRise_; }
  std::size_t structureCount() const { return structureSegments_.size(); }
  double structureC(std::size_t t) const { return params_.bodyC + structureRise_[t]; }
  // The segment-table index of tracked structure t.
  int structureSegment(std::size_t t) const { return structureSegments_[t]; }
  // Whether structure t is in its heat warning (held above warningC for warningHoldS).
  bool warning(std::size_t t) const { return warning_[t] != 0; }
  // Tracked structures whose warning began / ended in the last advance().
  const std::vector<int>& warningsEntered() const { return entered_; }
  const std::vector<int>& warningsLeft() const { return left_; }

  const ThermalParameters& parameters() const { return params_; }
  void setParameters(const ThermalParameters& p) { params_ = p; }
  // Cells across each axis and their edge (mm) along each axis.
  const Index3& cellDims() const { return dims_; }
  double cellVolumeMm3() const { return cellVolume_; }
  // The rise above body temperature of cell (a, b, c).
  float riseAt(int a, int b, int c) const { return rise_[index(a, b, c)]; }

 private:
  std::size_t index(int a, int b, int c) const { return (std::size_t(c) * dims_[1] + b) * dims_[0] + a; }
  // One step in parts, so that a haptic tick of 1 ms does a fiftieth of the conduction of a
  // 50 ms step (slab k of n along the cells' third axis) rather than all of it in one tick:
  // begin fixes the box and the burr, each slab reads the step's starting temperatures only, and
  // finish takes the new ones, puts in the step's heat and finds the warm box again.
  void beginStep(const Vec3& burrGrid, double radiusMm, bool irrigation);
  int conductSlab(int k, int n);  // returns the row after the slab
  void settleRows(int end);        // rows up to `end` take their new temperatures
  void finishStep();
  void noteWarm(int a, int b, int c, std::size_t v);  // grows the next warm box, structure maxima
  bool nearBurr(int a, int b, int c, double reachMm) const;
  void updateWarnings();

  ThermalParameters params_;
  int cellVoxels_[3] = {1, 1, 1};
  Vec3 cellMm_{1, 1, 1};
  Index3 dims_{0, 0, 0};
  double cellVolume_ = 1.0;
  std::vector<float> rise_, next_;
  std::vector<uint16_t> structureMask_;  // per cell: bit t = holds voxels of tracked structure t
  std::vector<int> structureSegments_;
  std::vector<double> structureRise_, hotFor_;
  std::vector<uint8_t> warning_;
  std::vector<int> entered_, left_;
  Index3 warmLo_{0, 0, 0}, warmHi_{-1, -1, -1};  // inclusive box of warm cells (empty: hi < lo)
  double pending_ = 0.0;   // simulation time not yet stepped (ticks of a step or more)
  double energyJ_ = 0.0;   // heat gathered since the last step
  int phase_ = 0;          // slabs of the current step done (ticks shorter than a step)
  Index3 boxLo_{0, 0, 0}, boxHi_{-1, -1, -1};    // the current step's cells
  Index3 burrLo_{0, 0, 0}, burrHi_{-1, -1, -1};  // within its reach of the burr (may be empty)
  Index3 nextWarmLo_{0, 0, 0}, nextWarmHi_{-1, -1, -1};
  int settledTo_ = 0;  // the box's rows below this have their new temperatures
  Vec3 stepBurr_{0, 0, 0};
  double stepRadius_ = 0.0;
  bool stepIrrigation_ = false;
  double burrRise_ = 0.0;
};

}  // namespace fivrs::sim
