// The drilling physics against what can be computed by hand: swept volumes, wall forces,
// non-penetration, shaft contact, warnings, device safety, determinism, undo.
#include <QtTest>

#include <cmath>

#include "DrillFixtures.h"
#include "core/DrilledAnatomy.h"
#include "sim/DrillSimulation.h"
#include "sim/ScenarioRunner.h"

using namespace fivrs;
using namespace fivrs::sim;

namespace {
constexpr double kPi = 3.14159265358979323846;

// A straight stroke along +x at y = z = c into the face x = 0, then a dwell that lets the
// burr reach the end point (the acceptance scenario, scaled).
Scenario straightStroke(double fromX, double toX, double c, double seconds, double burrMm, BurrType type = BurrType::Cutting) {
  Scenario s;
  auto w = [&](double t, double x, bool on, double speed) {
    Waypoint p;
    p.t = t; p.tip = {x, c, c}; p.axis = {-1, 0, 0}; p.drillOn = on; p.speed = speed;
    p.burr = {burrMm, type};
    return p;
  };
  s.waypoints = {w(0, fromX, true, 1.0), w(seconds, toX, true, 1.0), w(2 * seconds, toX, false, 0.0)};
  return s;
}

// Worst intrusion of material into the burr sphere at `centreLps`, in 1/255 voxel, brute force.
int worstIntrusion(const MaterialGrid& g, const Vec3& centreLps, double r) {
  const Vec3 c = g.lpsToGrid(centreLps);
  const double h = g.rampWidthMm();
  int worst = 0;
  const Index3& d = g.dims();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const double x = i * h - c[0], y = j * h - c[1], z = k * h - c[2];
        const double dist = std::sqrt(x * x + y * y + z * z);
        if (dist > r + h) continue;
        const double cover = std::clamp(0.5 - (dist - r) / h, 0.0, 1.0);
        const int allowed = int(255 * (1 - cover) + 0.5);
        worst = std::max(worst, int(g.occupancy()[g.geometry().linearIndex(i, j, k)]) - allowed);
      }
  return worst;
}
}  // namespace

class TestDrillSimulation : public QObject {
  Q_OBJECT
 private slots:
  void strokeRemovesTheSweptVolumeAtTwoResolutions() {
    // 4 mm burr, 6 mm into a 12 mm block: pi r^2 L + 2/3 pi r^3.
    const double r = 2.0, L = 6.0;
    const double expected = kPi * r * r * L + 2.0 / 3.0 * kPi * r * r * r;
    double removed[2];
    int q = 0;
    for (double h : {0.2, 0.1}) {
      auto block = test::makeBlock(12.0, h);
      DrillSimulation sim(*block);
      const ScenarioRunSummary s = runScenario(sim, straightStroke(-3, L, 6, 8, 4.0));
      removed[q++] = s.removedVolumeMm3;
      QVERIFY2(std::abs(s.removedVolumeMm3 / expected - 1) < 0.05,
               qPrintable(QString("h=%1: removed %2 mm3, expected %3").arg(h).arg(s.removedVolumeMm3).arg(expected)));
    }
    QVERIFY(std::abs(removed[1] / removed[0] - 1) < 0.05);
  }

  void removalFollowsAPhysicalRate() {
    // Pushed hard into bone for 1 s, the burr removes its nominal rate, whatever the voxel size;
    // a diamond burr of the same size removes about a third of that.
    auto run = [](double h, BurrType type) {
      auto block = test::makeBlock(12.0, h);
      DrillSimulation sim(*block);
      sim.setBurr({4.0, type});
      sim.step(test::inputAt({-3.0, 6, 6}, {-1, 0, 0}, false));
      for (int t = 0; t < 1000; ++t) sim.step(test::inputAt({3.0, 6, 6}, {-1, 0, 0}, true));
      return sim.removedVolumeMm3();
    };
    const double nominal = nominalRemovalRateMm3PerS({4.0, BurrType::Cutting});
    const double coarse = run(0.2, BurrType::Cutting), fine = run(0.1, BurrType::Cutting);
    QVERIFY2(std::abs(coarse / nominal - 1) < 0.1, qPrintable(QString::number(coarse)));
    QVERIFY2(std::abs(fine / coarse - 1) < 0.05, qPrintable(QString("%1 vs %2").arg(fine).arg(coarse)));
    const double diamond = run(0.2, BurrType::Diamond);
    QVERIFY(diamond < 0.5 * coarse && diamond > 0.2 * coarse);
  }

  void aPausedDrillRemovesNothingAndResumes() {
    // The instructor's pause: the switch stays off while drilling is asked for; the bone is still
    // felt; after resuming the same push removes bone again.
    auto block = test::makeBlock(12.0, 0.2);
    DrillSimulation sim(*block);
    sim.step(test::inputAt({-3.0, 6, 6}, {-1, 0, 0}, false));
    DrillParameters p = sim.parameters();
    p.paused = true;
    sim.setParameters(p);
    for (int t = 0; t < 300; ++t) sim.step(test::inputAt({1.0, 6, 6}, {-1, 0, 0}, true));
    QVERIFY(!sim.state().drillOn);
    QCOMPARE(sim.removedVolumeMm3(), 0.0);
    QVERIFY(sim.state().force[0] < -0.1);  // the wall pushes back
    p.paused = false;
    sim.setParameters(p);
    for (int t = 0; t < 300; ++t) sim.step(test::inputAt({1.0, 6, 6}, {-1, 0, 0}, true));
    QVERIFY(sim.state().drillOn);
    QVERIFY(sim.removedVolumeMm3() > 1.0);
  }

  void forceAtAFlatWallPointsOutOfItAndFollowsTheSpring() {
    auto block = test::makeBlock(10.0, 0.2);
    DrillSimulation sim(*block);
    sim.setBurr({2.0, BurrType::Cutting});
    const double depth = 0.5;  // goal this far behind the face x = 0 (the voxel face is at -0.1)
    DrillState s;
    for (int t = 0; t <= 200; ++t) s = sim.step(test::inputAt({-2.0 + t * (depth + 1.0) / 200.0, 5, 5}, {-1, 0, 0}, false));
    // Held still, so no damping adds to the spring.
    for (int t = 0; t < 20; ++t) s = sim.step(test::inputAt({depth - 1.0, 5, 5}, {-1, 0, 0}, false));
    QVERIFY(s.inContact);
    const double fx = s.force[0], fy = s.force[1], fz = s.force[2];
    QVERIFY2(fx < 0 && std::abs(fy) < 0.02 * std::abs(fx) && std::abs(fz) < 0.02 * std::abs(fx),
             qPrintable(QString("%1 %2 %3").arg(fx).arg(fy).arg(fz)));
    // The proxy rests on the surface: its centre one radius before the face, within a voxel.
    const double proxyX = s.burr.position[0];
    QVERIFY2(proxyX < -1.0 && proxyX > -1.0 - 0.3, qPrintable(QString::number(proxyX)));
    const double expected = sim.parameters().stiffnessNPerMm * (s.goal.position[0] - proxyX);
    QVERIFY(std::abs(-fx - expected) < 1e-6 + 0.02 * expected);
  }

  void forceIsClampedToTheDeviceMaximum() {
    auto block = test::makeBlock(10.0, 0.2);
    DrillSimulation sim(*block);
    DrillState s;
    for (int t = 0; t <= 100; ++t) s = sim.step(test::inputAt({-3.0 + t * 0.1, 5, 5}, {-1, 0, 0}, false));
    const double f = std::sqrt(s.force[0] * s.force[0] + s.force[1] * s.force[1] + s.force[2] * s.force[2]);
    QCOMPARE(f, sim.parameters().maxForceN);
  }

  void theProxyNeverPenetrates() {
    auto block = test::makeBlock(8.0, 0.25);
    DrillSimulation sim(*block);
    sim.setBurr({2.0, BurrType::Cutting});
    // In, diagonally along the face, and out again, the drill off: nothing may be entered.
    for (int t = 0; t <= 300; ++t) {
      const double f = t / 300.0;
      const Vec3 goal{-1.5 + 3.0 * std::sin(kPi * f), 2.0 + 4.0 * f, 3.0 + 2.0 * f};
      const DrillState& s = sim.step(test::inputAt(goal, {-1, 0.2, 0}, false));
      if (t % 10 == 0) {
        const int intrusion = worstIntrusion(sim.material(), s.burr.position, 1.0);
        QVERIFY2(intrusion <= BurrContact::kBlockTolerance, qPrintable(QString("tick %1: %2").arg(t).arg(intrusion)));
      }
    }
    QCOMPARE(sim.removedVolumeMm3(), 0.0);
  }

  void theShaftPushesBackWithoutCutting() {
    auto block = test::makeBlock(10.0, 0.2);
    DrillSimulation sim(*block);
    sim.setBurr({2.0, BurrType::Cutting});
    // Burr in the air 2 mm before the face, shaft tilted back into the block.
    const Vec3 axis{1.0, 0.0, 1.0};
    DrillState s;
    for (int t = 0; t < 50; ++t) s = sim.step(test::inputAt({-2.0, 5, 3}, axis, true));
    QVERIFY(s.inContact);
    QVERIFY2(s.force[0] < -0.1, qPrintable(QString::number(s.force[0])));
    QVERIFY(std::abs(s.torque[1]) > 0);
    QCOMPARE(sim.removedVolumeMm3(), 0.0);
  }

  void warningsEnterAndLeaveNearACriticalStructure() {
    // A nerve bar along y at x in [4, 5] mm inside the block; the burr slides over the face.
    auto block = test::makeBlock(10.0, 0.2, [](double x, double, double z) { return x >= 4 && x <= 5 && z <= 1.0; });
    DrillSimulation sim(*block);
    auto channel = std::make_shared<SimulationChannel>();
    sim.subscribe(channel);
    sim.setBurr({2.0, BurrType::Cutting});
    // Above the top face z = 10... the nerve lies at the bottom (z <= 1): approach from below.
    for (int t = 0; t <= 400; ++t) {
      const double x = -2.0 + 10.0 * t / 400.0;  // passes under the nerve at x = 4.5
      sim.step(test::inputAt({x, 5, -1.5}, {0, 0, -1}, false));
    }
    std::vector<SimEventKind> kinds;
    SimEvent e;
    while (channel->events()->pop(e))
      if (e.kind == SimEventKind::WarningEnter || e.kind == SimEventKind::WarningLeave) {
        QCOMPARE(e.segmentIndex, 1);
        kinds.push_back(e.kind);
      }
    QCOMPARE(int(kinds.size()), 2);
    QCOMPARE(kinds[0], SimEventKind::WarningEnter);
    QCOMPARE(kinds[1], SimEventKind::WarningLeave);
    QCOMPARE(sim.warningCount(), std::size_t(1));
  }

  void theVirtualFixtureProtectsCriticalVoxels() {
    auto block = test::makeBlock(10.0, 0.2, [](double x, double, double) { return x >= 2.0; });
    DrillParameters p;
    p.virtualFixture = true;
    DrillSimulation sim(*block, p);
    runScenario(sim, straightStroke(-3, 5, 5, 4, 2.0));
    QVERIFY(sim.removedBySegment()[0].voxels > 0);
    QCOMPARE(sim.removedBySegment()[1].volumeMm3, 0.0);
    QVERIFY(sim.state().burr.position[0] < 2.0 - 0.9);
  }

  void aDisconnectedPedalStopsTheDrillInTheSameTick() {
    auto block = test::makeBlock(10.0, 0.2);
    DrillSimulation sim(*block);
    auto channel = std::make_shared<SimulationChannel>();
    sim.subscribe(channel);
    for (int t = 0; t < 100; ++t) sim.step(test::inputAt({-2.0 + 0.03 * t, 5, 5}, {-1, 0, 0}, true));
    QVERIFY(sim.state().drillOn);
    const double before = sim.removedVolumeMm3();
    QVERIFY(before > 0);
    DrillInput lost = test::inputAt({1.5, 5, 5}, {-1, 0, 0}, true);
    lost.commandDeviceConnected = false;
    QVERIFY(!sim.step(lost).drillOn);
    for (int t = 0; t < 100; ++t) sim.step(lost);
    QCOMPARE(sim.removedVolumeMm3(), before);
    bool sawDisconnect = false, sawOff = false;
    SimEvent e;
    while (channel->events()->pop(e)) {
      sawDisconnect = sawDisconnect || e.kind == SimEventKind::DeviceDisconnected;
      sawOff = sawOff || (sawDisconnect && e.kind == SimEventKind::DrillOff);
    }
    QVERIFY(sawDisconnect && sawOff);
  }

  void theSameScenarioGivesIdenticalRemoval() {
    auto block = test::makeBlock(8.0, 0.2);
    std::vector<uint8_t> occupancy[2];
    uint64_t events[2];
    for (int run = 0; run < 2; ++run) {
      DrillSimulation sim(*block);
      runScenario(sim, straightStroke(-3, 4, 4, 3, 2.0));
      occupancy[run].assign(sim.material().occupancy(), sim.material().occupancy() + sim.material().voxelCount());
      events[run] = sim.removalEvents();
    }
    QVERIFY(events[0] > 0);
    QCOMPARE(events[0], events[1]);
    QVERIFY(occupancy[0] == occupancy[1]);
  }

  void undoRestoresTheLastStrokeAndResetEverything() {
    auto block = test::makeBlock(8.0, 0.2);
    DrillSimulation sim(*block);
    auto channel = std::make_shared<SimulationChannel>();
    sim.subscribe(channel);
    auto stroke = [&](double y) {
      for (int t = 0; t < 300; ++t) sim.step(test::inputAt({-1.5 + 0.01 * t, y, 4}, {-1, 0, 0}, true));
      for (int t = 0; t < 10; ++t) sim.step(test::inputAt({-3, y, 4}, {-1, 0, 0}, false));
    };
    stroke(2.5);
    const std::vector<uint8_t> afterFirst(sim.material().occupancy(), sim.material().occupancy() + sim.material().voxelCount());
    const double firstVolume = sim.removedVolumeMm3();
    stroke(5.5);
    QVERIFY(sim.removedVolumeMm3() > firstVolume);
    QVERIFY(sim.undoLastStroke() > 0);
    QVERIFY(std::vector<uint8_t>(sim.material().occupancy(), sim.material().occupancy() + sim.material().voxelCount()) == afterFirst);
    QCOMPARE(sim.removedVolumeMm3(), firstVolume);
    QVERIFY(sim.reset() > 0);
    QCOMPARE(sim.removedVolumeMm3(), 0.0);
    QCOMPARE(sim.removedBySegment()[0].voxels, uint64_t(0));
    // Every removal was answered by a restoration.
    uint64_t removals = 0, restorations = 0;
    VoxelRemoval rm;
    VoxelRestoration rs;
    while (channel->removals()->pop(rm)) ++removals;
    while (channel->restorations()->pop(rs)) ++restorations;
    QVERIFY(removals > 0);
    QCOMPARE(restorations, removals);
  }

  void drilledAnatomyClearsRemovedVoxels() {
    auto block = test::makeBlock(8.0, 0.2);
    DrillSimulation sim(*block);
    runScenario(sim, straightStroke(-3, 3, 4, 3, 2.0));
    const auto drilled = drilledAnatomy(*block, sim.removedMask());
    std::size_t cleared = 0, empty = 0;
    const uint8_t* lab = drilled->segmentation->layer(0).data<uint8_t>();
    const uint8_t* occ = drilled->occupancy->data<uint8_t>();
    for (std::size_t v = 0; v < sim.material().voxelCount(); ++v) {
      cleared += lab[v] == 0;
      empty += occ[v] == 0;
    }
    QCOMPARE(uint64_t(cleared), sim.removalEvents());
    QCOMPARE(empty, cleared);
    QVERIFY(cleared > 0);
    QVERIFY(drilled->image == drilled->segmentation->layerPtr(0));  // the label image follows
  }

  // A voxel removed before the session (a loaded drilled state) stays removed in the result.
  void earlierRemovalsStayRemoved() {
    auto block = test::makeBlock(4.0, 0.2);
    auto occupancy = std::make_shared<Volume>(block->geometry(), ScalarType::UInt8);
    std::fill(occupancy->bytes().begin(), occupancy->bytes().end(), uint8_t(255));
    occupancy->data<uint8_t>()[5] = 0;
    block->occupancy = occupancy;
    DrillSimulation sim(*block);
    const std::vector<uint8_t> removed = sim.removedMask();
    QCOMPARE(int(removed[5]), 1);
    QCOMPARE(std::count(removed.begin(), removed.end(), uint8_t(1)), std::ptrdiff_t(1));
  }
};

QTEST_GUILESS_MAIN(TestDrillSimulation)
#include "test_drill_simulation.moc"
