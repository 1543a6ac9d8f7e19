#include "CriticalProximity.h"

#include "CriticalDistanceField.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fivrs::sim {

CriticalProximity::CriticalProximity(const MaterialGrid& grid) : grid_(grid) {
  const Index3& d = grid.dims();
  const int B = MaterialGrid::kBrick;
  for (int a = 0; a < 3; ++a) brickDims_[a] = (d[a] + B - 1) / B;
  const std::size_t bricks = std::size_t(brickDims_[0]) * brickDims_[1] * brickDims_[2];
  std::vector<uint8_t> critical(256, 0);
  for (std::size_t s = 0; s < grid.segments().size(); ++s) critical[s + 1] = grid.segments()[s].critical;
  const uint8_t* codes = grid.segmentCodes();
  auto brickOf = [&](int i, int j, int k) {
    return (std::size_t(k / B) * brickDims_[1] + j / B) * brickDims_[0] + i / B;
  };
  // Only a structure's surface voxels: from outside it, the nearest voxel of a structure is
  // always on its surface, and a nerve has three times fewer of those than voxels.
  auto listed = [&](int i, int j, int k) {
    return critical[codes[grid.geometry().linearIndex(i, j, k)]] && onSegmentSurface(codes, d, i, j, k);
  };
  brickStart_.assign(bricks + 1, 0);
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        if (listed(i, j, k)) ++brickStart_[brickOf(i, j, k) + 1];
  for (std::size_t b = 0; b < bricks; ++b) brickStart_[b + 1] += brickStart_[b];
  voxels_.resize(brickStart_[bricks]);
  std::vector<uint32_t> fill(brickStart_.begin(), brickStart_.end() - 1);
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        if (listed(i, j, k)) voxels_[fill[brickOf(i, j, k)]++] = uint32_t(grid.geometry().linearIndex(i, j, k));
      }
}

int CriticalProximity::query(const Vec3& c, double radius, double reach, std::vector<double>& dist) const {
  dist.assign(grid_.segments().size(), std::numeric_limits<double>::infinity());
  if (voxels_.empty()) return -1;
  const Vec3& s = grid_.spacing();
  const Index3& d = grid_.dims();
  const double R = radius + reach;
  const int B = MaterialGrid::kBrick;
  Index3 lo, hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max(0, int(std::floor((c[a] - R) / s[a])) / B);
    hi[a] = std::min(brickDims_[a] - 1, int(std::ceil((c[a] + R) / s[a])) / B);
    if (c[a] + R < 0 || c[a] - R > (d[a] - 1) * s[a]) return -1;
  }
  const uint8_t* codes = grid_.segmentCodes();
  int nearest = -1;
  double best = std::numeric_limits<double>::infinity();
  const std::size_t nx = d[0], nxy = std::size_t(d[0]) * d[1];
  for (int bk = lo[2]; bk <= hi[2]; ++bk)
    for (int bj = lo[1]; bj <= hi[1]; ++bj)
      for (int bi = lo[0]; bi <= hi[0]; ++bi) {
        const std::size_t b = (std::size_t(bk) * brickDims_[1] + bj) * brickDims_[0] + bi;
        for (uint32_t q = brickStart_[b]; q < brickStart_[b + 1]; ++q) {
          const std::size_t v = voxels_[q];
          const double x = double(v % nx) * s[0] - c[0], y = double((v / nx) % d[1]) * s[1] - c[1],
                       z = double(v / nxy) * s[2] - c[2];
          const double surface = std::sqrt(x * x + y * y + z * z) - radius;
          if (surface > reach) continue;
          const int seg = codes[v] - 1;
          if (surface < dist[seg]) dist[seg] = surface;
          if (surface < best) {
            best = surface;
            nearest = seg;
          }
        }
      }
  return nearest;
}

}  // namespace fivrs::sim
