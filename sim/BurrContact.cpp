#include "BurrContact.h"

#include <algorithm>
#include <cmath>

namespace fivrs::sim {

namespace {
double length(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 addScaled(const Vec3& a, const Vec3& d, double s) { return {a[0] + d[0] * s, a[1] + d[1] * s, a[2] + d[2] * s}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
// Substeps one tick may take; beyond that the proxy catches up in the next tick.
constexpr int kMaxSubsteps = 24;
// Collision passes one tick may spend sliding along a surface.
constexpr int kMaxSlideChecks = 3;
}  // namespace

BurrContact::BurrContact(MaterialGrid& grid) : grid_(grid) {
  const Vec3& s = grid_.spacing();
  step_ = 0.5 * std::min({s[0], s[1], s[2]});
  rampInv_ = float(1.0 / grid_.rampWidthMm());
  criticalCode_.assign(256, 0);
  for (std::size_t i = 0; i < grid_.segments().size(); ++i) criticalCode_[i + 1] = grid_.segments()[i].critical;
  setBurr(burr_);
}

void BurrContact::setBurr(const Burr& burr) {
  burr_ = burr;
  radius_ = burr.radiusMm();
  const Vec3& s = grid_.spacing();
  const double w = grid_.rampWidthMm();
  const double halfDiagonal = 0.5 * length(s);
  // Covered voxels reach r + w/2. Inside r - w/2 - step the previous proxy position already left
  // at most the tolerance, so only this band can hold material the next step meets.
  const double outer = radius_ + 0.5 * w;
  outer2_ = float(outer * outer);
  shell_ = SphereShell(s, grid_.dims(), radius_ - 0.5 * w - step_ - halfDiagonal, outer + halfDiagonal);
  scratch_.reserve(shell_.offsets().size());
}

int BurrContact::allowedAt(float d) const {
  float t = (d - float(radius_)) * rampInv_ + 0.5f;
  t = t < 0.f ? 0.f : (t > 1.f ? 1.f : t);
  return int(t * 255.f + 0.5f);
}

template <typename Visit> void BurrContact::visitShell(const Vec3& c, Visit&& visit) const {
  const Vec3& s = grid_.spacing();
  const Index3& dims = grid_.dims();
  const Index3 b{int(std::lround(c[0] / s[0])), int(std::lround(c[1] / s[1])), int(std::lround(c[2] / s[2]))};
  const Index3& reach = shell_.reach();
  if (grid_.brickBoxEmpty({b[0] - reach[0], b[1] - reach[1], b[2] - reach[2]},
                          {b[0] + reach[0], b[1] + reach[1], b[2] + reach[2]}))
    return;
  const float rx = float(b[0] * s[0] - c[0]), ry = float(b[1] * s[1] - c[1]), rz = float(b[2] * s[2] - c[2]);
  const uint8_t* occ = grid_.occupancy();
  const int64_t base = (int64_t(b[2]) * dims[1] + b[1]) * dims[0] + b[0];
  const auto& offsets = shell_.offsets();
  bool inside = true;
  for (int a = 0; a < 3; ++a) inside = inside && b[a] - reach[a] >= 0 && b[a] + reach[a] < dims[a];
  if (inside) {
    for (const ShellOffset& o : offsets) {
      const int64_t v = base + o.linear;
      const uint8_t value = occ[v];
      if (value && visit(std::size_t(v), rx + o.x, ry + o.y, rz + o.z, value)) return;
    }
    return;
  }
  const auto& steps = shell_.steps();
  for (std::size_t q = 0; q < offsets.size(); ++q) {
    const int i = b[0] + steps[q][0], j = b[1] + steps[q][1], k = b[2] + steps[q][2];
    if (i < 0 || j < 0 || k < 0 || i >= dims[0] || j >= dims[1] || k >= dims[2]) continue;
    const int64_t v = base + offsets[q].linear;
    const uint8_t value = occ[v];
    if (value && visit(std::size_t(v), rx + offsets[q].x, ry + offsets[q].y, rz + offsets[q].z, value)) return;
  }
}

bool BurrContact::blockedAt(const Vec3& centre, Vec3* normal) const {
  bool blocked = false;
  double nx = 0, ny = 0, nz = 0;
  visitShell(centre, [&](std::size_t, float x, float y, float z, uint8_t value) {
    const float d2 = x * x + y * y + z * z;
    if (d2 >= outer2_) return false;
    const float d = std::sqrt(d2);
    const int excess = int(value) - allowedAt(d);
    if (excess <= kBlockTolerance) return false;
    blocked = true;
    if (!normal) return true;  // the answer is known
    const double w = excess / std::max(d, 1e-6f);
    nx -= x * w;
    ny -= y * w;
    nz -= z * w;
    return false;
  });
  if (normal) *normal = {nx, ny, nz};
  return blocked;
}

double BurrContact::cutToward(const Vec3& goal, double budgetMm3, MaterialChangeSink& sink) {
  const Vec3 u = sub(goal, proxy_);
  const double L = length(u);
  if (L < 1e-9 || budgetMm3 <= 0) {
    budgetCarry_ = 0;
    return 0.0;
  }
  const Vec3 ahead = addScaled(proxy_, u, std::min(L, step_) / L);
  double budget = budgetMm3 + budgetCarry_;
  budgetCarry_ = 0;

  scratch_.clear();
  const uint8_t* codes = grid_.segmentCodes();
  int protectedExcess = 0;
  visitShell(ahead, [&](std::size_t v, float x, float y, float z, uint8_t value) {
    const float d2 = x * x + y * y + z * z;
    if (d2 >= outer2_) return false;
    const float d = std::sqrt(d2);
    const int excess = int(value) - allowedAt(d);
    if (excess <= 0) return false;
    if (protectCritical_ && criticalCode_[codes[v]]) {
      protectedExcess = std::max(protectedExcess, excess);
      return false;
    }
    scratch_.push_back({v, d, int16_t(excess)});
    return false;
  });
  // Nearest first; the voxel index breaks ties so the order never depends on the platform.
  std::sort(scratch_.begin(), scratch_.end(), [](const Candidate& a, const Candidate& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.voxel < b.voxel;
  });

  const double unitVolume = grid_.voxelVolumeMm3() / 255.0;
  const auto& segments = grid_.segments();
  uint8_t* occ = grid_.occupancy();
  double removed = 0.0;
  int leftExcess = 0;
  std::size_t c = 0;
  for (; c < scratch_.size(); ++c) {
    const Candidate& cand = scratch_[c];
    const uint8_t code = codes[cand.voxel];
    const double hardness = code ? segments[code - 1].hardness : 1.0;
    const double unitCost = unitVolume * hardness;
    const int affordable = int(std::min(255.0, std::floor(budget / unitCost)));
    const int take = std::min<int>(cand.excess, affordable);
    if (take > 0) {
      const uint8_t before = occ[cand.voxel];
      const uint8_t after = uint8_t(before - take);
      grid_.setOccupancy(cand.voxel, after);
      sink.occupancyChanged(cand.voxel, before, after);
      budget -= take * unitCost;
      removed += take * unitVolume;
    }
    if (take < cand.excess) {
      leftExcess = cand.excess - take;
      budgetCarry_ = std::max(0.0, budget);  // less than one unit of this voxel: keep it
      break;
    }
  }
  for (std::size_t r = c + 1; r < scratch_.size(); ++r) leftExcess = std::max<int>(leftExcess, scratch_[r].excess);
  if (std::max(leftExcess, protectedExcess) <= kBlockTolerance) proxy_ = ahead;
  return removed;
}

MoveResult BurrContact::moveToward(const Vec3& goal) {
  MoveResult result;
  int slideChecks = 0;
  for (int iter = 0; iter < kMaxSubsteps; ++iter) {
    const Vec3 u = sub(goal, proxy_);
    const double L = length(u);
    if (L < 1e-9) break;
    const double stepLen = std::min(L, step_);
    const Vec3 c = addScaled(proxy_, u, stepLen / L);
    if (!blockedAt(c, nullptr)) {
      proxy_ = c;
      continue;
    }
    Vec3 n;
    blockedAt(c, &n);
    const double nl = length(n);
    if (nl < 1e-12) break;
    n = {n[0] / nl, n[1] / nl, n[2] / nl};
    result.blocked = true;
    result.normal = n;
    // Slide: drop the part of the motion that goes into the surface, keep the rest.
    const double into = dot(u, n);
    if (into >= 0) break;  // pushed from a side the normal does not explain: stay
    const Vec3 t = addScaled(u, n, -into);
    const double tl = length(t);
    if (tl < 1e-6 || ++slideChecks > kMaxSlideChecks) break;
    const Vec3 c2 = addScaled(proxy_, t, std::min(tl, step_) / tl);
    if (blockedAt(c2, nullptr)) break;
    proxy_ = c2;
  }
  return result;
}

}  // namespace fivrs::sim
