#include "BurrContact.h"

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
  for (std::size_t i = 0; i < grid_.segments().size(); ++i) {
    criticalCode_[i + 1] = grid_.segments()[i].critical;
    minHardness_ = std::min(minHardness_, grid_.segments()[i].hardness);
  }
  minHardness_ = std::max(minHardness_, 1e-3);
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
  shell_ = SphereShell(s, grid_.dims(), radius_ - 0.5 * w - step_ - halfDiagonal, outer + halfDiagonal,
                       halfDiagonal + step_);
  scratch_.reserve(shell_.offsets().size());
  invalidate();
}

template <typename Visit> void BurrContact::visitShell(const Vec3& c, const Vec3* ahead, Visit&& visit) const {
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
  const ShellOffset* offsets = shell_.offsets().data();
  bool inside = true;
  for (int a = 0; a < 3; ++a) inside = inside && b[a] - reach[a] >= 0 && b[a] + reach[a] < dims[a];
  std::array<std::pair<uint32_t, uint32_t>, SphereShell::kBins> ranges;
  const int rangeCount = shell_.rangesAhead(ahead, ranges);
  for (int r = 0; r < rangeCount; ++r) {
    if (inside) {
      for (uint32_t q = ranges[r].first; q < ranges[r].second; ++q) {
        const ShellOffset& o = offsets[q];
        const int64_t v = base + o.linear;
        const uint8_t value = occ[v];
        if (value && visit(std::size_t(v), rx + o.x, ry + o.y, rz + o.z, value)) return;
      }
      continue;
    }
    for (uint32_t q = ranges[r].first; q < ranges[r].second; ++q) {
      const ShellOffset& o = offsets[q];
      const int i = b[0] + o.di, j = b[1] + o.dj, k = b[2] + o.dk;
      if (i < 0 || j < 0 || k < 0 || i >= dims[0] || j >= dims[1] || k >= dims[2]) continue;
      const int64_t v = base + o.linear;
      const uint8_t value = occ[v];
      if (value && visit(std::size_t(v), rx + o.x, ry + o.y, rz + o.z, value)) return;
    }
  }
}

bool BurrContact::blockedAt(const Vec3& centre, const Vec3* ahead, Vec3* normal) const {
  bool blocked = false;
  double nx = 0, ny = 0, nz = 0;
  visitShell(centre, ahead, [&](std::size_t, float x, float y, float z, uint8_t value) {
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

void BurrContact::sortNearest(std::size_t begin, std::size_t count) {
  // The voxel index breaks distance ties, so the order never depends on the platform.
  auto nearer = [](const Candidate& a, const Candidate& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.voxel < b.voxel;
  };
  auto first = scratch_.begin() + std::ptrdiff_t(begin);
  auto last = scratch_.end();
  auto middle = first + std::ptrdiff_t(count);
  if (middle < last) std::nth_element(first, middle, last, nearer);
  std::sort(first, middle, nearer);
}

void BurrContact::gatherFront(const Vec3& centre, const Vec3& dir, double budget) {
  scratch_.clear();
  front_ = CutFront{};
  front_.valid = true;
  front_.centre = centre;
  const uint8_t* codes = grid_.segmentCodes();
  visitShell(centre, &dir, [&](std::size_t v, float x, float y, float z, uint8_t value) {
    const float d2 = x * x + y * y + z * z;
    if (d2 >= outer2_) return false;
    const float d = std::sqrt(d2);
    const int excess = int(value) - allowedAt(d);
    if (excess <= 0) return false;
    if (protectCritical_ && criticalCode_[codes[v]]) {
      front_.protectedExcess = std::max(front_.protectedExcess, excess);
      const float w = float(excess) / std::max(d, 1e-6f);
      front_.protectedNormal = {front_.protectedNormal[0] - x * w, front_.protectedNormal[1] - y * w,
                                front_.protectedNormal[2] - z * w};
      return false;
    }
    scratch_.push_back({v, d, x, y, z, int16_t(excess)});
    front_.blocking += excess > kBlockTolerance;
    return false;
  });
  // Nearest first. A tick's budget reaches only the first few dozen voxels, so only as many as it
  // could afford (twice over) are put in order; the rest when the budget gets to them.
  const double fullVoxelCost = grid_.voxelVolumeMm3() * minHardness_;
  front_.sorted = std::min(std::size_t(budget / fullVoxelCost) * 2 + 32, scratch_.size());
  sortNearest(0, front_.sorted);
}

double BurrContact::cutToward(const Vec3& goal, double budgetMm3, MaterialChangeSink& sink) {
  const Vec3 u = sub(goal, proxy_);
  const double L = length(u);
  if (L < 1e-9 || budgetMm3 <= 0) {
    budgetCarry_ = 0;
    return 0.0;
  }
  const Vec3 dir = scaled(u, 1.0 / L);
  Vec3 ahead = addScaled(proxy_, dir, std::min(L, step_));
  double budget = budgetMm3 + budgetCarry_;
  budgetCarry_ = 0;
  if (front_.valid && length(sub(ahead, front_.centre)) <= reuseMm_) ahead = front_.centre;
  else gatherFront(ahead, dir, budget);

  const double unitVolume = grid_.voxelVolumeMm3() / 255.0;
  const auto& segments = grid_.segments();
  const uint8_t* codes = grid_.segmentCodes();
  uint8_t* occ = grid_.occupancy();
  double removed = 0.0;
  std::size_t c = front_.next;
  for (; c < scratch_.size(); ++c) {
    if (c == front_.sorted) {
      sortNearest(c, scratch_.size() - c);
      front_.sorted = scratch_.size();
    }
    Candidate& cand = scratch_[c];
    const uint8_t code = codes[cand.voxel];
    const double unitCost = unitVolume * (code ? segments[code - 1].hardness : 1.0);
    const int affordable = int(std::min(255.0, std::floor(budget / unitCost)));
    const int take = std::min<int>(cand.excess, affordable);
    if (take > 0) {
      const uint8_t before = occ[cand.voxel];
      const uint8_t after = uint8_t(before - take);
      grid_.setOccupancy(cand.voxel, after);
      sink.occupancyChanged(cand.voxel, before, after);
      budget -= take * unitCost;
      removed += take * unitVolume;
      const bool wasBlocking = cand.excess > kBlockTolerance;
      cand.excess = int16_t(cand.excess - take);
      if (wasBlocking && cand.excess <= kBlockTolerance) --front_.blocking;
    }
    if (cand.excess > 0) {
      budgetCarry_ = std::max(0.0, budget);  // less than one unit of this voxel: keep it
      break;
    }
  }
  front_.next = c;

  if (front_.blocking == 0 && front_.protectedExcess <= kBlockTolerance) {
    proxy_ = ahead;
    invalidate();
    return removed;
  }
  // Still blocked: the normal of what is left, for the move that follows.
  Vec3 n = front_.protectedNormal;
  for (std::size_t r = c; r < scratch_.size(); ++r) {
    const Candidate& k = scratch_[r];
    if (k.excess <= kBlockTolerance) continue;
    const double w = k.excess / std::max(k.distance, 1e-6f);
    n = {n[0] - k.x * w, n[1] - k.y * w, n[2] - k.z * w};
  }
  hint_ = {true, ahead, n};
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
    if (hinted) n = hint_.normal;
    hint_.valid = false;
    if (!hinted && !blockedAt(c, &dir, &n)) {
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
