#include "SphereShell.h"

#include <algorithm>
#include <cmath>

namespace fivrs::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Cube-map cell of a direction: face (major axis and sign) and a kCells x kCells cell on it.
int binOf(double x, double y, double z) {
  const double ax = std::abs(x), ay = std::abs(y), az = std::abs(z);
  int face;
  double u, v, m;
  if (ax >= ay && ax >= az) { face = x > 0 ? 0 : 1; m = ax; u = y; v = z; }
  else if (ay >= az) { face = y > 0 ? 2 : 3; m = ay; u = x; v = z; }
  else { face = z > 0 ? 4 : 5; m = az; u = x; v = y; }
  const int n = SphereShell::kCells;
  const int cu = std::min(n - 1, int((u / m + 1) * 0.5 * n));
  const int cv = std::min(n - 1, int((v / m + 1) * 0.5 * n));
  return (face * n + cu) * n + cv;
}
}  // namespace

SphereShell::SphereShell(const Vec3& s, const Index3& dims, double innerMm, double outerMm, double slackMm)
    : inner_(std::max(0.0, innerMm)), outer_(outerMm) {
  const double in2 = inner_ * inner_, out2 = outer_ * outer_;
  int n[3];
  for (int a = 0; a < 3; ++a) n[a] = int(std::ceil(outer_ / s[a]));
  const int64_t nx = dims[0], nxy = int64_t(dims[0]) * dims[1];
  std::vector<std::pair<int, ShellOffset>> binned;
  for (int dk = -n[2]; dk <= n[2]; ++dk)
    for (int dj = -n[1]; dj <= n[1]; ++dj)
      for (int di = -n[0]; di <= n[0]; ++di) {
        const double x = di * s[0], y = dj * s[1], z = dk * s[2];
        const double d2 = x * x + y * y + z * z;
        if (d2 < in2 || d2 > out2 || d2 == 0) continue;
        binned.push_back({binOf(x, y, z), {di + nx * dj + nxy * dk, float(x), float(y), float(z), int16_t(di), int16_t(dj), int16_t(dk)}});
        reach_ = {std::max(reach_[0], std::abs(di)), std::max(reach_[1], std::abs(dj)), std::max(reach_[2], std::abs(dk))};
      }
  // Grouped by bin, memory order inside a bin (the lists are built in memory order already).
  std::stable_sort(binned.begin(), binned.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  binStart_.fill(0);
  std::array<Vec3, kBins> sum{};
  for (const auto& [bin, o] : binned) {
    ++binStart_[bin + 1];
    const double l = std::sqrt(double(o.x) * o.x + double(o.y) * o.y + double(o.z) * o.z);
    sum[bin] = {sum[bin][0] + o.x / l, sum[bin][1] + o.y / l, sum[bin][2] + o.z / l};
  }
  for (int b = 0; b < kBins; ++b) binStart_[b + 1] += binStart_[b];
  for (int b = 0; b < kBins; ++b) {
    const double l = std::sqrt(sum[b][0] * sum[b][0] + sum[b][1] * sum[b][1] + sum[b][2] * sum[b][2]);
    binAxis_[b] = l > 0 ? Vec3{sum[b][0] / l, sum[b][1] / l, sum[b][2] / l} : Vec3{1, 0, 0};
  }
  // Each bin's angular radius around its axis, widened by the slack seen from the inner radius.
  std::array<double, kBins> spread{};
  for (const auto& [bin, o] : binned) {
    const double l = std::sqrt(double(o.x) * o.x + double(o.y) * o.y + double(o.z) * o.z);
    const Vec3& a = binAxis_[bin];
    const double c = std::clamp((a[0] * o.x + a[1] * o.y + a[2] * o.z) / l, -1.0, 1.0);
    spread[bin] = std::max(spread[bin], std::acos(c));
  }
  const double slackAngle = std::asin(std::min(1.0, slackMm / std::max(inner_, 1e-6)));
  for (int b = 0; b < kBins; ++b) {
    const double limit = kPi / 2 + spread[b] + slackAngle;
    binCosLimit_[b] = limit >= kPi ? -2.0 : std::cos(limit);
  }
  offsets_.reserve(binned.size());
  for (const auto& entry : binned) offsets_.push_back(entry.second);
}

int SphereShell::rangesAhead(const Vec3* u, std::array<std::pair<uint32_t, uint32_t>, kBins>& ranges) const {
  if (!u) {
    ranges[0] = {0, uint32_t(offsets_.size())};
    return 1;
  }
  int count = 0;
  for (int b = 0; b < kBins; ++b) {
    if (binStart_[b] == binStart_[b + 1]) continue;
    const Vec3& a = binAxis_[b];
    if (a[0] * (*u)[0] + a[1] * (*u)[1] + a[2] * (*u)[2] <= binCosLimit_[b]) continue;
    if (count > 0 && ranges[count - 1].second == binStart_[b]) ranges[count - 1].second = binStart_[b + 1];
    else ranges[count++] = {binStart_[b], binStart_[b + 1]};
  }
  return count;
}

}  // namespace fivrs::sim
