// Heat at the burr (sim/ThermalModel.h) against what follows from its own equations, then in the
// drilling: energy in is energy held (no loss terms), conduction spreads it without losing any,
// heat rises without irrigation and stays bounded with it, a hot facial nerve raises the heat
// warning (recorded as events) and irrigation keeps it away, and a scripted run is the same every
// time.
#include <QtTest>

#include <cmath>

#include "DrillFixtures.h"
#include "sim/DrillSimulation.h"
#include "sim/ScenarioRunner.h"
#include "sim/ThermalModel.h"

using namespace fivrs;
using namespace fivrs::sim;

namespace {

// Heat held by the model: sum of rise * capacity * cell volume.
double heldJ(const ThermalModel& m) {
  double sum = 0;
  const Index3& d = m.cellDims();
  for (int c = 0; c < d[2]; ++c)
    for (int b = 0; b < d[1]; ++b)
      for (int a = 0; a < d[0]; ++a) sum += m.riseAt(a, b, c);
  return sum * m.parameters().heatCapacityJPerMm3K * m.cellVolumeMm3();
}

struct HeatRun {
  std::vector<double> burrC;  // per 0.1 s
  std::vector<SimEvent> events;
};

// A 4 mm diamond burr pushed with about 1 N (goal 1.25 mm ahead of the burr) into the face x = 0
// of a bone block at y = z = 8, drill on at full speed, for `seconds` (it advances about 1 mm/s);
// then `cool` s drill off.
HeatRun pushInto(const std::shared_ptr<Dataset>& block, double seconds, bool irrigation, double cool = 0.0) {
  DrillSimulation sim(*block);
  sim.setBurr({4.0, BurrType::Diamond});
  auto channel = std::make_shared<SimulationChannel>(ChannelOptions{false, false, false, true});
  sim.subscribe(channel);
  HeatRun run;
  DrillInput in = test::inputAt({-3.0, 8, 8}, {-1, 0, 0}, false);
  in.irrigation = irrigation;
  sim.step(in);
  const int ticks = int(seconds * 1000), coolTicks = int(cool * 1000);
  for (int t = 0; t < ticks + coolTicks; ++t) {
    const bool on = t < ticks;
    in = test::inputAt({sim.state().burr.position[0] + (on ? 1.25 : 0.0), 8, 8}, {-1, 0, 0}, on);
    in.irrigation = irrigation;
    const DrillState& s = sim.step(in);
    if (t % 100 == 99) run.burrC.push_back(s.burrTemperatureC);
    SimEvent e;
    while (channel->events()->pop(e)) run.events.push_back(e);
  }
  sim.finish();
  SimEvent e;
  while (channel->events()->pop(e)) run.events.push_back(e);
  return run;
}

int countEvents(const HeatRun& r, SimEventKind kind) {
  int n = 0;
  for (const SimEvent& e : r.events) n += e.kind == kind;
  return n;
}

}  // namespace

class TestThermalModel : public QObject {
  Q_OBJECT
 private slots:
  void theHeatPutInIsTheHeatHeld() {
    auto block = test::makeBlock(12.0, 0.25);
    const MaterialGrid grid(*block);
    ThermalParameters p;
    p.diffusivityMm2PerS = 0.0;
    p.ambientTauS = 1e30;
    ThermalModel m(grid, p);
    QCOMPARE(m.cellDims()[0], 12);  // 4 voxels of 0.25 mm: 1 mm cells
    // 1 W/N * 1 N * full speed for 2 s = 2 J.
    for (int t = 0; t < 2000; ++t) m.advance(0.001, {6, 6, 6}, 2.0, 1.0, 1.0, false);
    QVERIFY2(std::abs(heldJ(m) - 2.0) < 1e-3, qPrintable(QString("held %1 J").arg(heldJ(m))));
    QVERIFY(m.burrC() > 37.0 + 1.0);
    // Under irrigation half the heat goes in (and the cooling takes some).
    ThermalModel wet(grid, p);
    for (int t = 0; t < 2000; ++t) wet.advance(0.001, {6, 6, 6}, 2.0, 1.0, 1.0, true);
    QVERIFY(heldJ(wet) < 1.0);
  }

  void conductionSpreadsTheHeatWithoutLosingIt() {
    auto block = test::makeBlock(16.0, 0.5);
    const MaterialGrid grid(*block);
    ThermalParameters p;
    p.ambientTauS = 1e30;
    ThermalModel m(grid, p);
    // At the centre of cell (8, 8, 8): 1 mm cells of two 0.5 mm voxels, centres at c + 0.25 mm.
    const Vec3 source{8.25, 8.25, 8.25};
    for (int t = 0; t < 500; ++t) m.advance(0.001, source, 1.0, 1.0, 1.0, false);  // 0.5 J
    const double peak = m.burrC();
    // 5 s, no heat: the heat spreads about 2 mm, far from the block's faces (beyond them the
    // tissue is at body temperature, so heat that reaches them leaves).
    for (int t = 0; t < 5000; ++t) m.advance(0.001, source, 1.0, 0.0, 0.0, false);
    QVERIFY2(std::abs(heldJ(m) - 0.5) < 0.005, qPrintable(QString("held %1 J after 5 s").arg(heldJ(m))));
    QVERIFY(m.burrC() < peak);
    // Symmetric about the source: cells (8 -+ 3, 8, 8) and (8, 8, 11) alike.
    const float left = m.riseAt(5, 8, 8), right = m.riseAt(11, 8, 8), up = m.riseAt(8, 8, 11);
    QVERIFY2(left > 0 && std::abs(left - right) < 1e-3 * left && std::abs(left - up) < 1e-3 * left,
             qPrintable(QString("%1, %2, %3").arg(left).arg(right).arg(up)));
  }

  void aStepSpreadOverHapticTicksIsTheWholeStep() {
    // 50 ticks of 1 ms each conduct a slab of the 50 ms step; one call of 50 ms does it at once.
    auto block = test::makeBlock(12.0, 0.25);
    const MaterialGrid grid(*block);
    ThermalModel ticks(grid), steps(grid);
    for (int n = 0; n < 40; ++n) {
      const Vec3 burr{4.0 + 0.05 * n, 6.0, 6.0};
      for (int t = 0; t < 50; ++t) ticks.advance(0.001, burr, 2.0, 1.0, 1.0, n > 20);
      steps.advance(0.05, burr, 2.0, 1.0, 1.0, n > 20);
    }
    const Index3& d = ticks.cellDims();
    for (int c = 0; c < d[2]; ++c)
      for (int b = 0; b < d[1]; ++b)
        for (int a = 0; a < d[0]; ++a) QCOMPARE(ticks.riseAt(a, b, c), steps.riseAt(a, b, c));
    QVERIFY(ticks.burrC() > 37.5);
  }

  void heatRisesDryAndStaysBoundedUnderIrrigation() {
    auto block = test::makeBlock(16.0, 0.4);
    const HeatRun dry = pushInto(block, 10.0, false), wet = pushInto(block, 10.0, true);
    const double dryHalf = dry.burrC[4], dry5 = dry.burrC[49], dry10 = dry.burrC.back();
    double wetMax = 0;
    for (double c : wet.burrC) wetMax = std::max(wetMax, c);
    qInfo("diamond burr at 1 N, full speed: dry %.1f °C after 0.5 s, %.1f after 5 s, %.1f after 10 s; irrigated at most %.1f °C",
          dryHalf, dry5, dry10, wetMax);
    // Dry, the bone at the burr heats past the warning threshold and stays there while drilling.
    QVERIFY2(dryHalf < dry5 && dry5 > 45.0 && dry10 > 45.0, qPrintable(QString("dry: %1, %2, %3 °C").arg(dryHalf).arg(dry5).arg(dry10)));
    // Irrigated, it stays a few degrees above body temperature.
    QVERIFY2(wetMax < 41.0 && wetMax - 37.0 < 0.3 * (dry5 - 37.0), qPrintable(QString("irrigated: %1 °C").arg(wetMax)));
    QCOMPARE(countEvents(wet, SimEventKind::IrrigationOn), 1);
    QCOMPARE(countEvents(dry, SimEventKind::IrrigationOn), 0);
    // Drill off: the bone cools, faster under irrigation.
    const HeatRun dryCool = pushInto(block, 5.0, false, 5.0), wetCool = pushInto(block, 5.0, true, 5.0);
    QVERIFY(dryCool.burrC.back() < dryCool.burrC[49]);
    QVERIFY(wetCool.burrC.back() - 37.0 < 0.2 * (dryCool.burrC.back() - 37.0));
  }

  void aHotNerveRaisesTheHeatWarningAndIrrigationKeepsItAway() {
    // A facial-nerve bar 1.5 mm beyond where the burr is pushed (x >= 5.5 mm at y, z near 8).
    auto block = test::makeBlock(16.0, 0.25, [](double x, double y, double z) {
      return x >= 5.5 && x < 7.0 && std::abs(y - 8.0) < 3.0 && std::abs(z - 8.0) < 3.0;
    });
    DrillParameters p;
    p.virtualFixture = true;  // the burr stops at the nerve: only its heat reaches it
    auto run = [&](bool irrigation) {
      DrillSimulation sim(*block, p);
      auto channel = std::make_shared<SimulationChannel>(ChannelOptions{false, false, false, true});
      sim.subscribe(channel);
      std::vector<SimEvent> events;
      double hottest = 0;
      DrillInput in = test::inputAt({-3.0, 8, 8}, {-1, 0, 0}, false);
      for (int t = 0; t < 15000; ++t) {
        // In to x = 3 (1 mm of bone between the burr surface at 5 and the nerve at 5.5), then held.
        in = test::inputAt({std::min(3.0 + 1.25, sim.state().burr.position[0] + 1.25), 8, 8}, {-1, 0, 0}, true);
        in.irrigation = irrigation;
        const DrillState& s = sim.step(in);
        hottest = std::max(hottest, double(s.criticalTemperatureC[0]));
        SimEvent e;
        while (channel->events()->pop(e)) events.push_back(e);
      }
      sim.finish();
      SimEvent e;
      while (channel->events()->pop(e)) events.push_back(e);
      int heat = 0;
      for (const SimEvent& x : events)
        if (x.kind == SimEventKind::HeatWarningEnter) {
          ++heat;
          if (x.segmentIndex != 1 || !(x.value >= 45.0)) heat = -100;  // must name the nerve, at >= 45 °C
        }
      return std::pair{heat, hottest};
    };
    const auto [dryWarnings, dryHottest] = run(false);
    const auto [wetWarnings, wetHottest] = run(true);
    qInfo("facial nerve hottest: %.1f °C dry, %.1f °C irrigated", dryHottest, wetHottest);
    QVERIFY2(dryWarnings == 1, qPrintable(QString("%1 heat warnings dry (nerve at %2 °C)").arg(dryWarnings).arg(dryHottest)));
    QCOMPARE(wetWarnings, 0);
    QVERIFY(wetHottest < 40.0);
  }

  void aScriptedRunHeatsTheSameEveryTime() {
    // In for 3 s dry, then 2 s irrigated (the script's "irrigation"): the same temperatures tick
    // for tick on every run, warm while dry, cooling once irrigated.
    auto block = test::makeBlock(12.0, 0.25);
    Scenario s;
    auto w = [](double t, double x, bool irrigation) {
      Waypoint p;
      p.t = t; p.tip = {x, 6, 6}; p.axis = {-1, 0, 0}; p.drillOn = true; p.speed = 1.0; p.irrigation = irrigation;
      p.burr = {4.0, BurrType::Cutting};
      return p;
    };
    s.waypoints = {w(0, -3, false), w(3, 4, true), w(5, 4, true)};
    auto once = [&] {
      DrillSimulation sim(*block);
      sim.setBurr(s.waypoints.front().burr);
      std::vector<float> trace;
      for (int t = 0; t <= 5000; ++t) trace.push_back(sim.step(s.inputAt(t * 0.001, nullptr)).burrTemperatureC);
      return trace;
    };
    const std::vector<float> a = once(), b = once();
    QVERIFY(a == b);
    qInfo("scripted: %.2f °C at 3 s (dry), %.2f °C at 5 s (irrigated from 3 s)", a[3000], a[5000]);
    QVERIFY2(a[3000] > 38.0 && a[5000] < a[3000], qPrintable(QString("%1 then %2 °C").arg(a[3000]).arg(a[5000])));
  }
};

QTEST_GUILESS_MAIN(TestThermalModel)
#include "test_thermal_model.moc"
