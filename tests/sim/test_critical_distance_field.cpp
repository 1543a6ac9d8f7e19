// The live distance to critical structures (sim/CriticalDistanceField): exact to the voxel
// centres at any range, along a stroke, and what the simulation publishes every tick.
#include <QtTest>

#include <cmath>
#include <limits>

#include "DrillFixtures.h"
#include "sim/CriticalDistanceField.h"
#include "sim/DrillSimulation.h"

using namespace fivrs;
using namespace fivrs::sim;

namespace {
constexpr double kH = 0.25;              // voxel size, mm
const Vec3 kCentre{10.0, 10.0, 14.0};    // the nerve sphere (grid mm = LPS mm: origin 0, identity)
constexpr double kRadius = 2.0;

std::shared_ptr<Dataset> blockWithSphere() {
  return test::makeBlock(24.0, kH, [](double x, double y, double z) {
    const double dx = x - kCentre[0], dy = y - kCentre[1], dz = z - kCentre[2];
    return dx * dx + dy * dy + dz * dz <= kRadius * kRadius;
  });
}

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
}  // namespace

class TestCriticalDistanceField : public QObject {
  Q_OBJECT
 private slots:
  void distanceToASphereAlongAStrokeIsWithinHalfAVoxel() {
    auto d = blockWithSphere();
    MaterialGrid grid(*d);
    CriticalDistanceField field(grid);
    QCOMPARE(field.segments().size(), std::size_t(1));
    QCOMPARE(field.segments()[0], 1);  // the "Facial nerve" segment
    const double burr = 1.0;
    // A stroke from 25 mm away (far beyond any warning reach) to just outside the sphere.
    for (int n = 0; n <= 40; ++n) {
      const Vec3 c{kCentre[0] - 25.0 + n * 0.55, 10.0, 14.0 + 3.0};
      float out[DrillState::kMaxCriticalDistances];
      QCOMPARE(field.distances(c, burr, out), 0);
      const double truth = norm({c[0] - kCentre[0], c[1] - kCentre[1], c[2] - kCentre[2]}) - kRadius - burr;
      QVERIFY2(std::abs(out[0] - truth) <= kH / 2 + 1e-6,
               qPrintable(QString("at x=%1: %2 mm, sphere says %3").arg(c[0]).arg(out[0]).arg(truth)));
      const auto nearest = field.nearest(0, c, burr);
      QCOMPARE(float(nearest.distanceMm), out[0]);
      // The nearest voxel is on the sphere's surface, facing the burr.
      const Vec3 p = nearest.point;
      QVERIFY(std::abs(norm({p[0] - kCentre[0], p[1] - kCentre[1], p[2] - kCentre[2]}) - kRadius) <= kH);
    }
  }

  void treeAgreesWithBruteForceEverywhere() {
    // Random queries against a scan of every surface voxel: the k-d tree's pruning loses nothing.
    auto d = test::makeBlock(12.0, 0.5, [](double x, double y, double z) {
      return (x > 3 && x < 5 && y > 2 && z > 4 && z < 6) || (x - 9) * (x - 9) + (y - 9) * (y - 9) < 2;
    });
    MaterialGrid grid(*d);
    CriticalDistanceField field(grid);
    std::vector<Vec3> surface;
    const Index3& n = grid.dims();
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          if (grid.segmentCodes()[grid.geometry().linearIndex(i, j, k)] == 2 &&
              onSegmentSurface(grid.segmentCodes(), n, i, j, k))
            surface.push_back({i * 0.5, j * 0.5, k * 0.5});
    QVERIFY(surface.size() > 50);
    uint32_t seed = 12345;
    auto random = [&seed](double lo, double hi) {
      seed = seed * 1664525u + 1013904223u;
      return lo + (hi - lo) * double(seed >> 8) / double(1u << 24);
    };
    for (int q = 0; q < 500; ++q) {
      const Vec3 c{random(-10, 22), random(-10, 22), random(-10, 22)};
      double best = std::numeric_limits<double>::infinity();
      for (const Vec3& p : surface) best = std::min(best, norm({p[0] - c[0], p[1] - c[1], p[2] - c[2]}));
      QVERIFY(std::abs(field.nearest(0, c, 0.0).distanceMm - best) < 1e-4);
    }
  }

  void noCriticalSegmentTracksNothing() {
    // The block's nerve segment has no voxel: tracked, but never near.
    auto d = test::makeBlock(4.0, 0.5);
    float out[DrillState::kMaxCriticalDistances];
    {
      MaterialGrid grid(*d);
      CriticalDistanceField field(grid);
      QCOMPARE(field.segments().size(), std::size_t(1));
      QCOMPARE(field.distances({1, 1, 1}, 1.0, out), -1);
      QVERIFY(std::isinf(out[0]));
    }
    for (Segment& s : d->segmentation->segments()) s.critical = false;
    MaterialGrid grid(*d);
    CriticalDistanceField field(grid);
    QVERIFY(field.segments().empty());
    QCOMPARE(field.distances({1, 1, 1}, 1.0, out), -1);
  }

  void theSimulationPublishesEveryStructuresDistanceEveryTick() {
    auto d = blockWithSphere();
    DrillSimulation sim(*d);
    sim.waitForCriticalDistances();
    QVERIFY(sim.criticalDistanceField());
    // Outside the block, 20 mm from the sphere: beyond the warning reach, yet the distance is known.
    const Vec3 tip{-14.0, 10.0, 14.0};
    const DrillState& s = sim.step(test::inputAt(tip, {-1, 0, 0}, false));
    QCOMPARE(int(s.criticalDistanceCount), 1);
    const double burrRadius = s.burrSpec.radiusMm();
    // The burr centre sits on the tip's axis; its distance is whatever the field says for it.
    const Vec3 grid = sim.material().lpsToGrid(s.burr.position);
    const double truth = norm({grid[0] - kCentre[0], grid[1] - kCentre[1], grid[2] - kCentre[2]}) - kRadius - burrRadius;
    QVERIFY(truth > 15.0);
    QVERIFY(std::abs(s.criticalDistanceMm[0] - truth) <= kH / 2 + 1e-6);
    QCOMPARE(s.nearestCriticalSegment, 1);
    QCOMPARE(float(s.nearestCriticalMm), s.criticalDistanceMm[0]);
  }

  void distanceFixturePushesAwayBeforeContact() {
    // Only the nerve sphere: the burr moves through air towards it along +x.
    auto d = blockWithSphere();
    uint8_t* lab = d->segmentation->layer(0).data<uint8_t>();
    for (std::size_t v = 0; v < d->geometry().voxelCount(); ++v)
      if (lab[v] == 1) lab[v] = 0;
    DrillParameters p;
    p.distanceFixtureMm = 2.0;
    p.vibrationAmplitudeN = 0.0;
    DrillSimulation sim(*d, p);
    sim.waitForCriticalDistances();
    const double r = 2.0;  // the default burr: 4 mm
    QCOMPARE(sim.state().burrSpec.radiusMm(), r);
    for (double gap : {5.0, 3.0, 1.5, 0.5}) {
      // Burr centre `gap` mm from the sphere's nearest voxel centre along -x (the axis behind it).
      const Vec3 centre{kCentre[0] - kRadius - r - gap, kCentre[1], kCentre[2]};
      const DrillState& s = sim.step(test::inputAt(centre, {-1, 0, 0}, false));
      QVERIFY(std::abs(s.criticalDistanceMm[0] - gap) <= kH / 2 + 1e-6);
      const double expected = gap < p.distanceFixtureMm ? p.distanceFixtureStiffnessNPerMm * (p.distanceFixtureMm - s.criticalDistanceMm[0]) : 0.0;
      QVERIFY2(std::abs(s.force[0] + expected) < 0.02, qPrintable(QString("gap %1: Fx %2, expected %3").arg(gap).arg(s.force[0]).arg(-expected)));
      QVERIFY(std::abs(s.force[1]) < 0.02 && std::abs(s.force[2]) < 0.02);
    }
  }
};

QTEST_GUILESS_MAIN(TestCriticalDistanceField)
#include "test_critical_distance_field.moc"
