#include "CriticalDistanceField.h"

#include <algorithm>
#include <cmath>

namespace fivrs::sim {

bool onSegmentSurface(const uint8_t* codes, const Index3& d, int i, int j, int k) {
  const std::size_t v = (std::size_t(k) * d[1] + j) * d[0] + i;
  const uint8_t code = codes[v];
  const std::size_t step[3] = {1, std::size_t(d[0]), std::size_t(d[0]) * d[1]};
  const int at[3] = {i, j, k};
  for (int a = 0; a < 3; ++a) {
    if (at[a] == 0 || at[a] == d[a] - 1) return true;
    if (codes[v - step[a]] != code || codes[v + step[a]] != code) return true;
  }
  return false;
}

CriticalDistanceField::CriticalDistanceField(const MaterialGrid& grid) {
  const auto& segs = grid.segments();
  std::vector<int> treeOfCode(256, -1);
  for (std::size_t s = 0; s < segs.size() && segments_.size() < DrillState::kMaxCriticalDistances; ++s) {
    if (!segs[s].critical) continue;
    treeOfCode[s + 1] = int(segments_.size());
    segments_.push_back(int(s));
  }
  trees_.resize(segments_.size());
  if (segments_.empty()) return;
  const Index3& d = grid.dims();
  const Vec3& sp = grid.spacing();
  const uint8_t* codes = grid.segmentCodes();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const int t = treeOfCode[codes[(std::size_t(k) * d[1] + j) * d[0] + i]];
        if (t < 0 || !onSegmentSurface(codes, d, i, j, k)) continue;
        trees_[t].points.push_back({float(i * sp[0]), float(j * sp[1]), float(k * sp[2])});
      }
  for (Tree& tree : trees_) build(tree.points, 0, tree.points.size(), 0);
}

namespace {
float coordinate(const float* p, int axis) { return p[axis]; }
}  // namespace

void CriticalDistanceField::build(std::vector<Point>& pts, std::size_t lo, std::size_t hi, int depth) {
  // Iterative over the right half, recursive over the left: depth stays log2(n).
  while (hi - lo > 1) {
    const int axis = depth % 3;
    const std::size_t mid = lo + (hi - lo) / 2;
    std::nth_element(pts.begin() + long(lo), pts.begin() + long(mid), pts.begin() + long(hi),
                     [axis](const Point& a, const Point& b) {
                       return coordinate(&a.x, axis) < coordinate(&b.x, axis);
                     });
    build(pts, lo, mid, depth + 1);
    lo = mid + 1;
    ++depth;
  }
}

void CriticalDistanceField::search(const std::vector<Point>& pts, std::size_t lo, std::size_t hi, int depth,
                                   const float q[3], float& bestSq, std::size_t& best) {
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    const Point& p = pts[mid];
    const float dx = p.x - q[0], dy = p.y - q[1], dz = p.z - q[2];
    const float dSq = dx * dx + dy * dy + dz * dz;
    if (dSq < bestSq) {
      bestSq = dSq;
      best = mid;
    }
    const int axis = depth % 3;
    const float split = q[axis] - coordinate(&p.x, axis);
    // The side of the query first; the other side only if the splitting plane is nearer than
    // the best found so far.
    const std::size_t nearLo = split < 0 ? lo : mid + 1, nearHi = split < 0 ? mid : hi;
    const std::size_t farLo = split < 0 ? mid + 1 : lo, farHi = split < 0 ? hi : mid;
    search(pts, nearLo, nearHi, depth + 1, q, bestSq, best);
    if (split * split >= bestSq) return;
    lo = farLo;
    hi = farHi;
    ++depth;
  }
}

CriticalDistanceField::Nearest CriticalDistanceField::nearest(std::size_t t, const Vec3& c, double radius) const {
  Nearest n;
  const std::vector<Point>& pts = trees_[t].points;
  if (pts.empty()) return n;
  const float q[3] = {float(c[0]), float(c[1]), float(c[2])};
  float bestSq = std::numeric_limits<float>::infinity();
  std::size_t best = 0;
  search(pts, 0, pts.size(), 0, q, bestSq, best);
  n.distanceMm = std::sqrt(double(bestSq)) - radius;
  n.point = {pts[best].x, pts[best].y, pts[best].z};
  return n;
}

int CriticalDistanceField::distances(const Vec3& c, double radius, float* out) const {
  int nearestTree = -1;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < trees_.size(); ++t) {
    const double d = nearest(t, c, radius).distanceMm;
    out[t] = float(d);
    if (d < best) {
      best = d;
      nearestTree = int(t);
    }
  }
  return nearestTree;
}

}  // namespace fivrs::sim
