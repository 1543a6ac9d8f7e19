#include "ThermalModel.h"

#include <algorithm>
#include <cmath>

namespace fivrs::sim {

namespace {
constexpr float kWarmRise = 1e-3f;  // °C: a cell this close to body temperature is left alone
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
  pending_ += dt;
  while (pending_ >= params_.stepS) {
    pending_ -= params_.stepS;
    step(burrGrid, radiusMm, energyJ_ / params_.stepS, irrigation);
    energyJ_ = 0.0;
  }
}

void ThermalModel::step(const Vec3& burr, double radiusMm, double powerW, bool irrigation) {
  const double dt = params_.stepS;
  // Cells around the burr: those heated (centre within r + 1 mm) and those irrigated (within
  // 2 mm of the burr surface).
  const double heatReach = radiusMm + 1.0, coolReach = radiusMm + 2.0;
  Index3 lo, hi;
  for (int a = 0; a < 3; ++a) {
    // Cell a's centre sits at (a * n + (n - 1) / 2) voxels, i.e. (a + 0.5) * cell - voxel / 2 mm.
    const double offset = 0.5 * cellMm_[a] - 0.5 * cellMm_[a] / cellVoxels_[a];
    lo[a] = std::max(0, int(std::floor((burr[a] - coolReach - offset) / cellMm_[a])));
    hi[a] = std::min(dims_[a] - 1, int(std::ceil((burr[a] + coolReach - offset) / cellMm_[a])));
  }
  auto centre = [&](int a, int c) { return (c + 0.5) * cellMm_[a] - 0.5 * cellMm_[a] / cellVoxels_[a]; };
  auto distance2 = [&](int a, int b, int c) {
    const double x = centre(0, a) - burr[0], y = centre(1, b) - burr[1], z = centre(2, c) - burr[2];
    return x * x + y * y + z * z;
  };
  const bool nearGrid = lo[0] <= hi[0] && lo[1] <= hi[1] && lo[2] <= hi[2];
  int heated = 0;
  if (nearGrid && powerW > 0)
    for (int c = lo[2]; c <= hi[2]; ++c)
      for (int b = lo[1]; b <= hi[1]; ++b)
        for (int a = lo[0]; a <= hi[0]; ++a) heated += distance2(a, b, c) <= heatReach * heatReach;
  if (heated > 0) {
    const float rise = float(powerW * dt / (heated * params_.heatCapacityJPerMm3K * cellVolume_));
    for (int c = lo[2]; c <= hi[2]; ++c)
      for (int b = lo[1]; b <= hi[1]; ++b)
        for (int a = lo[0]; a <= hi[0]; ++a)
          if (distance2(a, b, c) <= heatReach * heatReach) rise_[index(a, b, c)] += rise;
    if (warmHi_[0] < warmLo_[0]) {
      warmLo_ = lo;
      warmHi_ = hi;
    } else {
      for (int a = 0; a < 3; ++a) warmLo_[a] = std::min(warmLo_[a], lo[a]), warmHi_[a] = std::max(warmHi_[a], hi[a]);
    }
  }
  if (warmHi_[0] < warmLo_[0]) {  // nothing warm anywhere
    burrRise_ = 0.0;
    updateStructures();
    return;
  }

  // Conduction, irrigation and ambient cooling over the warm box and one cell around it.
  Index3 blo, bhi;
  for (int a = 0; a < 3; ++a) blo[a] = std::max(0, warmLo_[a] - 1), bhi[a] = std::min(dims_[a] - 1, warmHi_[a] + 1);
  const double kx = params_.diffusivityMm2PerS * dt / (cellMm_[0] * cellMm_[0]);
  const double ky = params_.diffusivityMm2PerS * dt / (cellMm_[1] * cellMm_[1]);
  const double kz = params_.diffusivityMm2PerS * dt / (cellMm_[2] * cellMm_[2]);
  const double ambient = dt / params_.ambientTauS, irrigated = dt / params_.irrigationTauS;
  const std::size_t sx = 1, sy = std::size_t(dims_[0]), sz = std::size_t(dims_[0]) * dims_[1];
  for (int c = blo[2]; c <= bhi[2]; ++c)
    for (int b = blo[1]; b <= bhi[1]; ++b)
      for (int a = blo[0]; a <= bhi[0]; ++a) {
        const std::size_t v = index(a, b, c);
        const double t = rise_[v];
        // Beyond the anatomy's grid the tissue is at body temperature.
        const double xm = a > 0 ? rise_[v - sx] : 0.0, xp = a + 1 < dims_[0] ? rise_[v + sx] : 0.0;
        const double ym = b > 0 ? rise_[v - sy] : 0.0, yp = b + 1 < dims_[1] ? rise_[v + sy] : 0.0;
        const double zm = c > 0 ? rise_[v - sz] : 0.0, zp = c + 1 < dims_[2] ? rise_[v + sz] : 0.0;
        double n = t + kx * (xm + xp - 2 * t) + ky * (ym + yp - 2 * t) + kz * (zm + zp - 2 * t) - ambient * t;
        if (irrigation && distance2(a, b, c) <= coolReach * coolReach) n -= irrigated * t;
        next_[v] = float(n);
      }
  Index3 wlo{dims_[0], dims_[1], dims_[2]}, whi{-1, -1, -1};
  double burrRise = 0.0;
  for (int c = blo[2]; c <= bhi[2]; ++c)
    for (int b = blo[1]; b <= bhi[1]; ++b)
      for (int a = blo[0]; a <= bhi[0]; ++a) {
        const std::size_t v = index(a, b, c);
        rise_[v] = next_[v];
        if (rise_[v] > kWarmRise) {
          wlo = {std::min(wlo[0], a), std::min(wlo[1], b), std::min(wlo[2], c)};
          whi = {std::max(whi[0], a), std::max(whi[1], b), std::max(whi[2], c)};
        }
        if (nearGrid && distance2(a, b, c) <= heatReach * heatReach) burrRise = std::max(burrRise, double(rise_[v]));
      }
  warmLo_ = wlo;
  warmHi_ = whi;
  burrRise_ = burrRise;
  updateStructures();
}

void ThermalModel::updateStructures() {
  std::fill(structureRise_.begin(), structureRise_.end(), 0.0);
  if (!structureSegments_.empty() && warmHi_[0] >= warmLo_[0])
    for (int c = warmLo_[2]; c <= warmHi_[2]; ++c)
      for (int b = warmLo_[1]; b <= warmHi_[1]; ++b)
        for (int a = warmLo_[0]; a <= warmHi_[0]; ++a) {
          const std::size_t v = index(a, b, c);
          for (uint16_t m = structureMask_[v]; m; m &= uint16_t(m - 1)) {
            const int t = __builtin_ctz(m);
            structureRise_[std::size_t(t)] = std::max(structureRise_[std::size_t(t)], double(rise_[v]));
          }
        }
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
