// The pose math on GLM (sim/streams/Pose.cpp, devices/PoseMath.h) against the hand-written
// formula it replaced, in the same run: rotating the drill axis is on the haptic path (a few
// times per tick), so GLM has to cost nothing there.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include "Benchmark.h"
#include "sim/streams/Pose.h"

namespace fivrs::bench {
namespace {

// The formula Pose.cpp had before GLM: v' = v + 2w (u x v) + 2 u x (u x v), u = (x, y, z).
// Not inlined, like sim::rotate (another translation unit): the same call on both sides.
[[gnu::noinline]] Vec3 rotateByHand(const sim::Quat& q, const Vec3& v) {
  const double ux = q[0], uy = q[1], uz = q[2], w = q[3];
  const double cx = uy * v[2] - uz * v[1], cy = uz * v[0] - ux * v[2], cz = ux * v[1] - uy * v[0];
  const double ccx = uy * cz - uz * cy, ccy = uz * cx - ux * cz, ccz = ux * cy - uy * cx;
  return {v[0] + 2 * (w * cx + ccx), v[1] + 2 * (w * cy + ccy), v[2] + 2 * (w * cz + ccz)};
}

struct Times {
  double glmNs = 0, handNs = 0;
};

// Nanoseconds per rotation, best of 7 interleaved rounds of 1 M rotations each.
Times measure() {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  const std::size_t n = 1 << 20;
  std::vector<sim::Quat> qs(n);
  std::vector<Vec3> vs(n);
  for (std::size_t k = 0; k < n; ++k) {
    sim::Quat q{g(rng), g(rng), g(rng), g(rng)};
    const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double& c : q) c /= len;
    qs[k] = q;
    vs[k] = {g(rng), g(rng), g(rng)};
  }
  auto round = [&](auto rotate) {
    double sink = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < n; ++k) sink += rotate(qs[k], vs[k])[0];
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / n;
    volatile double keep = sink;  // the loop's result is used
    (void)keep;
    return ns;
  };
  Times best{1e9, 1e9};
  for (int r = 0; r < 7; ++r) {
    best.glmNs = std::min(best.glmNs, round([](const sim::Quat& q, const Vec3& v) { return sim::rotate(q, v); }));
    best.handNs = std::min(best.handNs, round(rotateByHand));
  }
  return best;
}

const Times& times() {
  static const Times t = measure();
  return t;
}

const Register glmRotate("pose_rotate_ns", [] {
  return Figure{times().glmNs, "ns", "lower", "one quaternion rotation of a vector (sim::rotate, GLM), best of 7 rounds of 1 M"};
}, Needs::Nothing);
const Register glmRatio("pose_rotate_glm_vs_hand_ratio", [] {
  return Figure{times().glmNs / times().handNs, "x", "lower",
                "GLM's rotation against the hand-written formula it replaced, same data, same run (1.0: no cost)"};
}, Needs::Nothing);

}  // namespace
}  // namespace fivrs::bench
