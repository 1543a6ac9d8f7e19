// drill_tick_{p50,p99}_us_<d>mm_0.1mm: one haptic tick (proxy, cutting, force, shaft, critical
// proximity) while a burr cuts its way into solid bone at 0.1 mm voxels, per burr size.
#include <chrono>
#include <cmath>
#include <map>

#include "Benchmark.h"
#include "sim/DrillSimulation.h"
#include "sim/DrillFixtures.h"

namespace fivrs::bench {
namespace {

// A 20 mm bone cube at 0.1 mm (8 M voxels) with a critical bar near the stroke, so proximity
// queries find voxels every tick.
std::shared_ptr<Dataset> boneBlock() {
  return test::makeBlock(20.0, 0.1, [](double, double y, double z) { return std::hypot(y - 14.5, z - 10.0) < 0.6; });
}

struct TickTimes {
  double p50 = 0, p99 = 0;
};

// 3 s at 1 kHz: the goal runs into the face and on, faster than the burr can cut, then sideways,
// so every tick cuts, slides and feels the force limit.
TickTimes measure(const Dataset& block, double diameter) {
  sim::DrillSimulation simulation(block);
  simulation.setBurr({diameter, sim::BurrType::Cutting});
  const double r = diameter / 2;
  std::vector<double> us;
  us.reserve(3000);
  for (int t = 0; t < 3000; ++t) {
    const double s = t / 1000.0;
    sim::DrillInput in;
    const Vec3 tip{-r - 0.5 + 3.0 * s, 10.0 + (s > 1.5 ? 1.5 * (s - 1.5) : 0.0), 10.0};
    in.goal = sim::Pose::fromTipAndAxis(tip, {-1, 0, 0.3});
    in.drillOn = true;
    in.speed = 1.0;
    const auto t0 = std::chrono::steady_clock::now();
    simulation.step(in);
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  return {median(us), percentile(us, 99)};
}

const Dataset& sharedBlock() {
  static const std::shared_ptr<Dataset> block = boneBlock();
  return *block;
}

void registerBurr(double d) {
  const QString size = QString::number(d, 'g', 3);
  static std::map<double, TickTimes> cache;
  auto times = [d]() -> TickTimes {
    auto it = cache.find(d);
    if (it == cache.end()) it = cache.emplace(d, measure(sharedBlock(), d)).first;
    return it->second;
  };
  const QString what = QString(
      "%1 mm cutting burr cutting into a 20 mm bone cube at 0.1 mm voxels (8 M voxels) for 3000 ticks "
      "at 1 kHz, goal running ahead of the cut then sideways: proxy, removal, force, shaft and critical "
      "proximity per tick, one core").arg(size);
  new Register("drill_tick_p99_us_" + size + "mm_0.1mm", [times, what]() {
    return Figure{times().p99, "us", "lower", "99th percentile of one tick: " + what + " (goal for 6 mm: < 250 us)"};
  }, Needs::Nothing);
  new Register("drill_tick_p50_us_" + size + "mm_0.1mm", [times, what]() {
    return Figure{times().p50, "us", "lower", "median tick: " + what};
  }, Needs::Nothing);
}

const bool registered = [] {
  for (double d : {1.0, 2.0, 4.0, 6.0}) registerBurr(d);
  return true;
}();

}  // namespace
}  // namespace fivrs::bench
