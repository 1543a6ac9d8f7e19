#include "ThermalModel.h"

#include <algorithm>
#include <cmath>

namespace fivrs::sim {

namespace {
constexpr float kWarmRise = 1e-2f;  // °C: a cell this close to body temperature is left alone
}

ThermalModel::ThermalModel(const MaterialGrid& grid, const ThermalParameters& params, std::size_t maxStructures)
    : params_(params) {
  const Index3& vd = grid.dims();
  for (int a = 0; a < 3; ++a) {
    cellVoxels_[a] = std::max(1, int(std::lround(1.0 / grid.spacing()[a])));
    dims_[a] = (vd[a] + cellVoxels_[a] - 1) / cellVoxels_[a];
    cellMm_[a] = cellVoxels_[a] * grid.spacing()[a];
  }
  cellVolume_ = cellMm_[0] * cellMm_[1] * cellMm_[2];
  const std::size_t cells = std::size_t(dims_[0]) * dims_[1] * dims_[2];
  rise_.assign(cells, 0.f);
  next_.assign(cells, 0.f);
  structureMask_.assign(cells, 0);

  // Tracked structures: the critical segments in table order (DrillState's order).
  std::vector<int> bitOfSegment(grid.segments().size(), -1);
  for (std::size_t s = 0; s < grid.segments().size() && structureSegments_.size() < std::min<std::size_t>(maxStructures, 16); ++s)
    if (grid.segments()[s].critical) {
      bitOfSegment[s] = int(structureSegments_.size());
      structureSegments_.push_back(int(s));
    }
  structureRise_.assign(structureSegments_.size(), 0.0);
  hotFor_.assign(structureSegments_.size(), 0.0);
  warning_.assign(structureSegments_.size(), 0);
  if (structureSegments_.empty()) return;
  const uint8_t* codes = grid.segmentCodes();
  for (int k = 0; k < vd[2]; ++k)
    for (int j = 0; j < vd[1]; ++j)
      for (int i = 0; i < vd[0]; ++i) {
        const uint8_t code = codes[grid.geometry().linearIndex(i, j, k)];
        if (!code || bitOfSegment[code - 1] < 0) continue;
        structureMask_[index(i / cellVoxels_[0], j / cellVoxels_[1], k / cellVoxels_[2])] |= uint16_t(1u << bitOfSegment[code - 1]);
      }
}

void ThermalModel::advance(double dt, const Vec3& burrGrid, double radiusMm, double cuttingForceN, double speed,
                           bool irrigation) {
  entered_.clear();
  left_.clear();
  const double power = params_.heatPerNewtonW * std::max(0.0, cuttingForceN) * std::clamp(speed, 0.0, 1.0) *
                       (irrigation ? params_.irrigatedHeatFactor : 1.0);
  energyJ_ += power * dt;
  const int slabs = int(std::lround(params_.stepS / dt));
  if (slabs >= 2) {  // haptic ticks: a slab of the step per tick
    if (phase_ == 0) beginStep(burrGrid, radiusMm, irrigation);
    const int computed = conductSlab(phase_, slabs);
    // The rows before the last one computed are read by no later slab: they take their new
    // temperatures now (the last one is still the next slab's neighbour).
    settleRows(computed - 1);
    if (++phase_ >= slabs) {
      phase_ = 0;
      settleRows(boxHi_[2] + 1);
      finishStep();
    }
    return;
  }
  pending_ += dt;  // coarse ticks: whole steps
  while (pending_ >= params_.stepS - 1e-12) {
    pending_ -= params_.stepS;
    beginStep(burrGrid, radiusMm, irrigation);
    conductSlab(0, 1);
    settleRows(boxHi_[2] + 1);
    finishStep();
  }
}

bool ThermalModel::nearBurr(int a, int b, int c, double reachMm) const {
  // Cell c's centre along an axis sits at (c * n + (n - 1) / 2) voxels, i.e. (c + 0.5) * cell - voxel / 2.
  const int cell[3] = {a, b, c};
  double d2 = 0;
  for (int q = 0; q < 3; ++q) {
    const double centre = (cell[q] + 0.5) * cellMm_[q] - 0.5 * cellMm_[q] / cellVoxels_[q];
    d2 += (centre - stepBurr_[q]) * (centre - stepBurr_[q]);
  }
  return d2 <= reachMm * reachMm;
}

void ThermalModel::beginStep(const Vec3& burr, double radiusMm, bool irrigation) {
  stepBurr_ = burr;
  stepRadius_ = radiusMm;
  stepIrrigation_ = irrigation;
  // The warm cells and one around them, plus those the burr heats or irrigates this step.
  const double reach = radiusMm + 2.0;
  Index3 lo = warmLo_, hi = warmHi_;
  for (int q = 0; q < 3; ++q) {
    const double offset = 0.5 * cellMm_[q] - 0.5 * cellMm_[q] / cellVoxels_[q];
    const int blo = std::max(0, int(std::floor((burr[q] - reach - offset) / cellMm_[q])));
    const int bhi = std::min(dims_[q] - 1, int(std::ceil((burr[q] + reach - offset) / cellMm_[q])));
    if (warmHi_[0] < warmLo_[0]) lo[q] = blo, hi[q] = bhi;  // nothing warm: the burr's box only
    else lo[q] = std::min(lo[q] - 1, blo), hi[q] = std::max(hi[q] + 1, bhi);
    boxLo_[q] = std::max(0, lo[q]);
    boxHi_[q] = std::min(dims_[q] - 1, hi[q]);
    burrLo_[q] = blo;
    burrHi_[q] = bhi;
  }
  settledTo_ = boxLo_[2];
  nextWarmLo_ = dims_;
  nextWarmHi_ = {-1, -1, -1};
  std::fill(structureRise_.begin(), structureRise_.end(), 0.0);
}

void ThermalModel::noteWarm(int a, int b, int c, std::size_t v) {
  if (rise_[v] <= kWarmRise) return;
  nextWarmLo_ = {std::min(nextWarmLo_[0], a), std::min(nextWarmLo_[1], b), std::min(nextWarmLo_[2], c)};
  nextWarmHi_ = {std::max(nextWarmHi_[0], a), std::max(nextWarmHi_[1], b), std::max(nextWarmHi_[2], c)};
  for (uint16_t m = structureMask_[v]; m; m &= uint16_t(m - 1)) {
    double& hottest = structureRise_[std::size_t(__builtin_ctz(m))];
    hottest = std::max(hottest, double(rise_[v]));
  }
}

void ThermalModel::settleRows(int end) {
  if (boxHi_[0] < boxLo_[0] || boxHi_[1] < boxLo_[1] || boxHi_[2] < boxLo_[2]) return;
  for (; settledTo_ < end; ++settledTo_) {
    const int c = settledTo_;
    for (int b = boxLo_[1]; b <= boxHi_[1]; ++b)
      for (int a = boxLo_[0]; a <= boxHi_[0]; ++a) {
        const std::size_t v = index(a, b, c);
        rise_[v] = next_[v];
        noteWarm(a, b, c, v);
      }
  }
}

int ThermalModel::conductSlab(int k, int n) {
  if (boxHi_[0] < boxLo_[0] || boxHi_[1] < boxLo_[1] || boxHi_[2] < boxLo_[2]) return 0;
  const double dt = params_.stepS;
  const double kx = params_.diffusivityMm2PerS * dt / (cellMm_[0] * cellMm_[0]);
  const double ky = params_.diffusivityMm2PerS * dt / (cellMm_[1] * cellMm_[1]);
  const double kz = params_.diffusivityMm2PerS * dt / (cellMm_[2] * cellMm_[2]);
  const double ambient = dt / params_.ambientTauS, irrigated = dt / params_.irrigationTauS;
  const double coolReach = stepRadius_ + 2.0;
  const std::size_t sx = 1, sy = std::size_t(dims_[0]), sz = std::size_t(dims_[0]) * dims_[1];
  const int depth = boxHi_[2] - boxLo_[2] + 1;
  const int c0 = boxLo_[2] + depth * k / n, c1 = boxLo_[2] + depth * (k + 1) / n;
  for (int c = c0; c < c1; ++c)
    for (int b = boxLo_[1]; b <= boxHi_[1]; ++b)
      for (int a = boxLo_[0]; a <= boxHi_[0]; ++a) {
        const std::size_t v = index(a, b, c);
        const double t = rise_[v];
        // Beyond the anatomy's grid the tissue is at body temperature.
        const double xm = a > 0 ? rise_[v - sx] : 0.0, xp = a + 1 < dims_[0] ? rise_[v + sx] : 0.0;
        const double ym = b > 0 ? rise_[v - sy] : 0.0, yp = b + 1 < dims_[1] ? rise_[v + sy] : 0.0;
        const double zm = c > 0 ? rise_[v - sz] : 0.0, zp = c + 1 < dims_[2] ? rise_[v + sz] : 0.0;
        double next = t + kx * (xm + xp - 2 * t) + ky * (ym + yp - 2 * t) + kz * (zm + zp - 2 * t) - ambient * t;
        if (stepIrrigation_ && t > 0 && a >= burrLo_[0] && a <= burrHi_[0] && b >= burrLo_[1] && b <= burrHi_[1] &&
            c >= burrLo_[2] && c <= burrHi_[2] && nearBurr(a, b, c, coolReach))
          next -= irrigated * t;
        next_[v] = float(next);
      }
  return c1;
}

void ThermalModel::finishStep() {
  burrRise_ = 0.0;
  // The step's friction heat, spread over the cells within r + 1 mm of the burr centre (inside
  // the burr's own box; none when the burr is outside the anatomy).
  const double heatReach = stepRadius_ + 1.0;
  int heated = 0;
  for (int c = burrLo_[2]; c <= burrHi_[2]; ++c)
    for (int b = burrLo_[1]; b <= burrHi_[1]; ++b)
      for (int a = burrLo_[0]; a <= burrHi_[0]; ++a) heated += nearBurr(a, b, c, heatReach);
  const float rise = heated > 0 ? float(energyJ_ / (heated * params_.heatCapacityJPerMm3K * cellVolume_)) : 0.f;
  energyJ_ = 0.0;
  for (int c = burrLo_[2]; c <= burrHi_[2]; ++c)
    for (int b = burrLo_[1]; b <= burrHi_[1]; ++b)
      for (int a = burrLo_[0]; a <= burrHi_[0]; ++a) {
        if (!nearBurr(a, b, c, heatReach)) continue;
        const std::size_t v = index(a, b, c);
        rise_[v] += rise;
        noteWarm(a, b, c, v);
        burrRise_ = std::max(burrRise_, double(rise_[v]));
      }
  warmLo_ = nextWarmLo_;
  warmHi_ = nextWarmHi_;
  updateWarnings();
}

void ThermalModel::updateWarnings() {
  for (std::size_t t = 0; t < structureSegments_.size(); ++t) {
    const double c = structureC(t);
    if (c >= params_.warningC) {
      hotFor_[t] += params_.stepS;
      if (!warning_[t] && hotFor_[t] >= params_.warningHoldS - 1e-9) {
        warning_[t] = 1;
        entered_.push_back(int(t));
      }
    } else {
      hotFor_[t] = 0.0;  // the hold counts only time spent above the threshold without a break
      if (warning_[t] && c < params_.warningC - params_.warningHysteresisC) {
        warning_[t] = 0;
        left_.push_back(int(t));
      }
    }
  }
}

}  // namespace fivrs::sim
