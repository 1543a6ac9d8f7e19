// thermal_tick_p99_us_512: the heat model's share of one 1 kHz haptic tick (sim/ThermalModel.h:
// a fiftieth of a 50 ms step per tick) on a 512^3 anatomy at 0.2 mm
// after a minute of drilling that swept a 30 x 20 mm cavity floor, so the warm box it updates is
// as large as a long session makes it.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "Benchmark.h"
#include "sim/DrillFixtures.h"
#include "sim/ThermalModel.h"

namespace fivrs::bench {
namespace {

Figure thermalTick() {
  auto block = test::makeBlock(102.4, 0.2);  // 512^3 voxels
  const sim::MaterialGrid grid(*block);
  sim::ThermalModel model(grid);
  // A minute of a 4 mm burr at 1 N sweeping rows 2 mm apart across 30 mm, 20 mm deep into y.
  const double dt = 0.001;
  Vec3 burr{36, 50, 40};
  for (int t = 0; t < 60000; ++t) {
    const double s = t * dt;
    const int row = int(s / 6.0);            // 6 s per row, 10 rows
    const double along = std::fmod(s, 6.0) / 6.0 * 30.0;
    burr = {36.0 + (row % 2 ? 30.0 - along : along), 50.0, 40.0 + 2.0 * row};
    model.advance(dt, burr, 2.0, 1.0, 1.0, false);
  }
  std::vector<double> us;
  for (int k = 0; k < 3000; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    model.advance(dt, burr, 2.0, 1.0, 1.0, false);
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  const Index3& d = model.cellDims();
  return Figure{percentile(us, 99), "us", "lower",
                QString("99th percentile of the heat model's part of one haptic tick (3000 ticks at 1 kHz) on a 512^3 "
                        "anatomy at 0.2 mm (%1 x %2 x %3 cells of 1 mm) after a minute of drilling across a 30 x 20 mm "
                        "floor; median %4 us, max %5 us, one core (the whole tick's goal: < 250 us p99 for a 6 mm burr)")
                    .arg(d[0]).arg(d[1]).arg(d[2]).arg(median(us), 0, 'f', 1).arg(*std::max_element(us.begin(), us.end()), 0, 'f', 0)};
}

const Register thermal("thermal_tick_p99_us_512", thermalTick, Needs::Nothing);

}  // namespace
}  // namespace fivrs::bench
