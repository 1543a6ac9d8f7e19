#include "BurrContact.h"

#include "BoneDensity.h"

#include <algorithm>
#include <cmath>

namespace fivrs::sim {

namespace {
double length(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 scaled(const Vec3& v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }
Vec3 addScaled(const Vec3& a, const Vec3& d, double s) { return {a[0] + d[0] * s, a[1] + d[1] * s, a[2] + d[2] * s}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
// Substeps one tick may take; beyond that the proxy catches up in the next tick.
constexpr int kMaxSubsteps = 24;
// Steps one tick may slide along a surface once the burr is in contact.
constexpr int kMaxSlideSteps = 2;
}  // namespace

BurrContact::BurrContact(MaterialGrid& grid) : grid_(grid) {
  const Vec3& s = grid_.spacing();
  step_ = 0.5 * std::min({s[0], s[1], s[2]});
  reuseMm_ = 0.1 * std::min({s[0], s[1], s[2]});
  rampInv_ = float(1.0 / grid_.rampWidthMm());
  criticalCode_.assign(256, 0);
  for (std::size_t i = 0; i < grid_.segments().size(); ++i) criticalCode_[i + 1] = grid_.segments()[i].critical;
  // Every burr of the standard set gets its shell now, so changing burrs during a session (on the
  // haptic thread) allocates nothing.
  for (double d : kBurrDiametersMm) shellFor(0.5 * d);
  setBurr(burr_);
}

const SphereShell& BurrContact::shellFor(double radiusMm) {
  for (const auto& [radius, shell] : shells_)
    if (radius == radiusMm) return *shell;
  const Vec3& s = grid_.spacing();
  const double w = grid_.rampWidthMm();
  const double halfDiagonal = 0.5 * length(s);
  // Covered voxels reach r + w/2. Inside r - w/2 - step the previous proxy position already left
  // at most the tolerance, so only this band can hold material the next step meets; the shell is
  // placed on the nearest voxel, so both ends widen by the half diagonal.
  const double outer = radiusMm + 0.5 * w;
  shells_.emplace_back(radiusMm, std::make_unique<SphereShell>(s, grid_.dims(), radiusMm - 0.5 * w - step_ - halfDiagonal,
                                                               outer + halfDiagonal));
  return *shells_.back().second;
}

void BurrContact::setBurr(const Burr& burr) {
  burr_ = burr;
  radius_ = burr.radiusMm();
  const double outer = radius_ + 0.5 * grid_.rampWidthMm();
  outer2_ = float(outer * outer);
  shell_ = &shellFor(radius_);  // a burr outside the standard set builds its shell here, once
  slack_ = float(0.5 * length(grid_.spacing()) + step_);
  invalidate();
}

BurrContact::Placement BurrContact::place(const Vec3& c) const {
  Placement p;
  const Vec3& s = grid_.spacing();
  const Index3& dims = grid_.dims();
  p.base = {int(std::lround(c[0] / s[0])), int(std::lround(c[1] / s[1])), int(std::lround(c[2] / s[2]))};
  const Index3& reach = shell_->reach();
  const Index3& b = p.base;
  p.empty = grid_.brickBoxEmpty({b[0] - reach[0], b[1] - reach[1], b[2] - reach[2]},
                                {b[0] + reach[0], b[1] + reach[1], b[2] + reach[2]});
  p.rx = float(b[0] * s[0] - c[0]);
  p.ry = float(b[1] * s[1] - c[1]);
  p.rz = float(b[2] * s[2] - c[2]);
  p.linear = (int64_t(b[2]) * dims[1] + b[1]) * dims[0] + b[0];
  p.inside = true;
  for (int a = 0; a < 3; ++a) p.inside = p.inside && b[a] - reach[a] >= 0 && b[a] + reach[a] < dims[a];
  return p;
}

bool BurrContact::blockedAt(const Vec3& centre, const Vec3* ahead, Vec3* normal) const {
  if (normal) *normal = {0, 0, 0};
  const Placement at = place(centre);
  if (at.empty) return false;
  const Index3& dims = grid_.dims();
  const uint8_t* occ = grid_.occupancy();
  bool blocked = false;
  double nx = 0, ny = 0, nz = 0;
  for (const ShellOffset& o : shell_->offsets()) {
    if (!aheadOf(o, ahead)) continue;
    if (!at.inside) {
      const int i = at.base[0] + o.di, j = at.base[1] + o.dj, k = at.base[2] + o.dk;
      if (i < 0 || j < 0 || k < 0 || i >= dims[0] || j >= dims[1] || k >= dims[2]) continue;
    }
    const uint8_t value = occ[at.linear + o.linear];
    if (!value) continue;
    const float x = at.rx + o.x, y = at.ry + o.y, z = at.rz + o.z;
    const float d2 = x * x + y * y + z * z;
    if (d2 >= outer2_) continue;
    const float d = std::sqrt(d2);
    const int excess = int(value) - allowedAt(d);
    if (excess <= kBlockTolerance) continue;
    blocked = true;
    if (!normal) return true;  // the answer is known
    const double w = excess / std::max(d, 1e-6f);
    nx -= x * w;
    ny -= y * w;
    nz -= z * w;
  }
  if (normal) *normal = {nx, ny, nz};
  return blocked;
}

double BurrContact::cutToward(const Vec3& goal, double budgetMm3, MaterialChangeSink& sink) {
  advanced_ = false;
  const Vec3 u = sub(goal, proxy_);
  const double L = length(u);
  if (L < 1e-9 || budgetMm3 <= 0) {
    budgetCarry_ = 0;
    return 0.0;
  }
  const Vec3 dir = scaled(u, 1.0 / L);
  const Vec3 ahead = addScaled(proxy_, dir, std::min(L, step_));
  if (!front_.valid || length(sub(ahead, front_.centre)) > reuseMm_) {
    front_ = CutFront{};
    front_.valid = true;
    front_.centre = ahead;
    front_.dir = dir;
    front_.at = place(ahead);
    if (front_.at.empty) front_.cursor = shell_->offsets().size();
  }
  double budget = budgetMm3 + budgetCarry_;
  budgetCarry_ = 0;

  const Placement& at = front_.at;
  const Index3& dims = grid_.dims();
  const uint8_t* codes = grid_.segmentCodes();
  const auto& segments = grid_.segments();
  const auto& offsets = shell_->offsets();
  uint8_t* occ = grid_.occupancy();
  const double unitVolume = grid_.voxelVolumeMm3() / 255.0;
  double removed = 0.0;
  std::size_t& q = front_.cursor;
  for (; q < offsets.size(); ++q) {
    const ShellOffset& o = offsets[q];
    if (!aheadOf(o, &front_.dir)) continue;
    const Index3 ijk{at.base[0] + o.di, at.base[1] + o.dj, at.base[2] + o.dk};
    if (!at.inside && (ijk[0] < 0 || ijk[1] < 0 || ijk[2] < 0 || ijk[0] >= dims[0] || ijk[1] >= dims[1] || ijk[2] >= dims[2]))
      continue;
    const std::size_t v = std::size_t(at.linear + o.linear);
    const uint8_t value = occ[v];
    if (!value) continue;
    const float x = at.rx + o.x, y = at.ry + o.y, z = at.rz + o.z;
    const float d2 = x * x + y * y + z * z;
    if (d2 >= outer2_) continue;
    const int excess = int(value) - allowedAt(std::sqrt(d2));
    if (excess <= 0) continue;
    const uint8_t code = codes[v];
    if (protectCritical_ && criticalCode_[code]) {
      front_.protectedExcess = std::max(front_.protectedExcess, excess);
      continue;
    }
    double unitCost = unitVolume * (code ? segments[code - 1].hardness : 1.0);
    if (densityScale_) unitCost *= densityScale_[v] * (1.0 / kDensityScaleOne);
    const int take = std::min<int>(excess, int(std::min(255.0, std::floor(budget / unitCost))));
    if (take > 0) {
      const uint8_t after = uint8_t(value - take);
      grid_.setOccupancy(v, ijk, after);
      sink.occupancyChanged(v, ijk, value, after);
      budget -= take * unitCost;
      removed += take * unitVolume;
    }
    if (take < excess) {
      budgetCarry_ = std::max(0.0, budget);  // less than one unit of this voxel: keep it
      break;                                 // resume at this voxel next tick
    }
  }
  if (q >= offsets.size() && front_.protectedExcess <= kBlockTolerance) {
    proxy_ = ahead;
    invalidate();
    advanced_ = true;
    return removed;
  }
  // Not through yet: the move that follows is blocked here, against the cut direction (or, at a
  // protected structure, wherever the search finds it).
  hint_ = {true, front_.centre, scaled(front_.dir, -1.0)};
  return removed;
}

MoveResult BurrContact::moveToward(const Vec3& goal) {
  MoveResult result;
  for (int iter = 0; iter < kMaxSubsteps; ++iter) {
    const Vec3 u = sub(goal, proxy_);
    const double L = length(u);
    if (L < 1e-9) break;
    const Vec3 dir = scaled(u, 1.0 / L);
    const Vec3 c = addScaled(proxy_, dir, std::min(L, step_));
    Vec3 n;
    const bool hinted = iter == 0 && hint_.valid && length(sub(c, hint_.centre)) <= reuseMm_;
    hint_.valid = false;
    if (hinted && front_.protectedExcess <= kBlockTolerance) {
      // The burr is cutting its way along the push direction (which already holds any sideways
      // part): it does not slide as well.
      result.blocked = true;
      result.normal = hint_.normal;
      break;
    }
    if (!blockedAt(c, &dir, &n)) {
      proxy_ = c;
      front_.valid = false;
      continue;
    }
    const double nl = length(n);
    if (nl < 1e-12) break;
    n = scaled(n, 1.0 / nl);
    result.blocked = true;
    result.normal = n;
    // Slide: drop the part of the motion that goes into the surface, keep the rest.
    const double into = dot(u, n);
    if (into >= 0) break;  // pushed from a side the normal does not explain: stay
    const Vec3 t = addScaled(u, n, -into);
    double left = length(t);
    if (left < 1e-6) break;
    const Vec3 tdir = scaled(t, 1.0 / left);
    for (int k = 0; k < kMaxSlideSteps && left > 1e-9; ++k) {
      const double stepLen = std::min(left, step_);
      const Vec3 c2 = addScaled(proxy_, tdir, stepLen);
      if (blockedAt(c2, &tdir, nullptr)) break;
      proxy_ = c2;
      front_.valid = false;
      left -= stepLen;
    }
    break;
  }
  return result;
}

}  // namespace fivrs::sim
