#include "SphereShell.h"

#include <algorithm>
#include <cmath>

namespace fivrs::sim {

SphereShell::SphereShell(const Vec3& s, const Index3& dims, double innerMm, double outerMm)
    : inner_(std::max(0.0, innerMm)), outer_(outerMm) {
  const double in2 = inner_ * inner_, out2 = outer_ * outer_;
  int n[3];
  for (int a = 0; a < 3; ++a) n[a] = int(std::ceil(outer_ / s[a]));
  const int64_t nx = dims[0], nxy = int64_t(dims[0]) * dims[1];
  std::vector<std::pair<double, ShellOffset>> list;
  for (int dk = -n[2]; dk <= n[2]; ++dk)
    for (int dj = -n[1]; dj <= n[1]; ++dj)
      for (int di = -n[0]; di <= n[0]; ++di) {
        const double x = di * s[0], y = dj * s[1], z = dk * s[2];
        const double d2 = x * x + y * y + z * z;
        if (d2 < in2 || d2 > out2) continue;
        list.push_back({d2, {di + nx * dj + nxy * dk, float(x), float(y), float(z), int16_t(di), int16_t(dj), int16_t(dk)}});
        reach_ = {std::max(reach_[0], std::abs(di)), std::max(reach_[1], std::abs(dj)), std::max(reach_[2], std::abs(dk))};
      }
  // Nearest first; memory order among equals (the list was built in memory order).
  std::stable_sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  offsets_.reserve(list.size());
  for (const auto& entry : list) offsets_.push_back(entry.second);
}

}  // namespace fivrs::sim
