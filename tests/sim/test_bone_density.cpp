// Bone that feels like its CT (sim/BoneDensity.h): the documented curve, which images count as
// a CT under the segmentation, and the drilling it changes: a block of two densities needs more
// force at the same feed and more time at the same push through its denser half, and ends with
// the same removed volume as a uniform block; an air cell inside a bone segment gives way (the
// force drops); the real chest CT under 3D Slicer's segmentation makes its ribs' dense cortex
// harder than their marrow.
#include <QtTest>

#include <cmath>
#include <functional>

#include "DrillFixtures.h"
#include "io/DataSource.h"
#include "sim/BoneDensity.h"
#include "sim/DrillSimulation.h"

using namespace fivrs;
using namespace fivrs::sim;

namespace {

// makeBlock's bone cube with a CT under it: `hu` gives each voxel's density from its centre (mm).
std::shared_ptr<Dataset> blockWithCt(double sizeMm, double h, const std::function<double(double, double, double)>& hu) {
  auto d = test::makeBlock(sizeMm, h);
  const ImageGeometry& g = d->segmentation->geometry();
  d->modality = "CT";
  d->image = std::make_shared<Volume>(g, ScalarType::Int16);
  int16_t* v = d->image->data<int16_t>();
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) v[g.linearIndex(i, j, k)] = int16_t(std::lround(hu(i * h, j * h, k * h)));
  return d;
}

struct Sample {
  double x;      // burr centre along the stroke (mm)
  double force;  // cutting force (N)
};

// Feeds the goal along +x at y = z = c from x0 at `speed` mm/s until x1 (drill on), then holds
// it there for `dwell` s; every tick's burr position and cutting force.
std::vector<Sample> feed(DrillSimulation& sim, double x0, double x1, double c, double speed, double dwell) {
  std::vector<Sample> out;
  const double dt = 1.0 / sim.parameters().rateHz;
  sim.step(test::inputAt({x0, c, c}, {-1, 0, 0}, false));
  for (double t = 0, x = x0; t < (x1 - x0) / speed + dwell; t += dt) {
    x = std::min(x1, x0 + speed * t);
    const DrillState& s = sim.step(test::inputAt({x, c, c}, {-1, 0, 0}, true));
    out.push_back({s.burr.position[0], s.cuttingForceN});
  }
  return out;
}

double meanForce(const std::vector<Sample>& s, double from, double to) {
  double sum = 0;
  int n = 0;
  for (const Sample& x : s)
    if (x.x >= from && x.x < to) sum += x.force, ++n;
  return n ? sum / n : 0.0;
}

// Ticks with the burr centre in [from, to).
int ticksWithin(const std::vector<Sample>& s, double from, double to) {
  int n = 0;
  for (const Sample& x : s) n += x.x >= from && x.x < to;
  return n;
}

// Pushes with a constant force: the goal always `leadMm` ahead of the burr, along +x.
std::vector<Sample> push(DrillSimulation& sim, double x0, double x1, double c, double leadMm) {
  std::vector<Sample> out;
  sim.step(test::inputAt({x0, c, c}, {-1, 0, 0}, false));
  double x = x0;
  for (int t = 0; t < 60000 && x < x1; ++t) {
    const DrillState& s = sim.step(test::inputAt({x + leadMm, c, c}, {-1, 0, 0}, true));
    x = s.burr.position[0];
    out.push_back({x, s.cuttingForceN});
  }
  return out;
}

// Two halves along x: trabecular (400 HU) below x = 5 mm, cortical (1600 HU) above.
double twoDensities(double x, double, double) { return x < 5.0 ? 400.0 : 1600.0; }

}  // namespace

class TestBoneDensity : public QObject {
  Q_OBJECT
 private slots:
  void theCurveRisesThroughItsDocumentedPoints() {
    QCOMPARE(densityHardness(-1000), 0.03);
    QCOMPARE(densityHardness(-3000), 0.03);  // flat beyond the ends
    QCOMPARE(densityHardness(1200), 1.0);
    QCOMPARE(densityHardness(4000), 1.4);
    QCOMPARE(densityHardness(1000), 0.85);  // linear between 800 (0.7) and 1200 (1.0)
    QCOMPARE(densityHardness(std::nan("")), 0.03);
    double last = 0;
    for (double hu = -1000; hu <= 2000; hu += 50) {
      QVERIFY(densityHardness(hu) >= last);
      last = densityHardness(hu);
    }
  }

  void onlyACtsHounsfieldUnitsUnderTheSegmentationCount() {
    auto ct = blockWithCt(2.0, 0.5, twoDensities);
    QCOMPARE(hounsfieldProblem(*ct), std::string());
    auto labels = test::makeBlock(2.0, 0.5);  // the image is the label map itself
    QVERIFY2(hounsfieldProblem(*labels).find("label map") != std::string::npos, hounsfieldProblem(*labels).c_str());
    auto mr = blockWithCt(2.0, 0.5, twoDensities);
    mr->modality = "MR";
    QVERIFY2(hounsfieldProblem(*mr).find("MR, not CT") != std::string::npos, hounsfieldProblem(*mr).c_str());
    auto unknown = blockWithCt(2.0, 0.5, [](double, double, double) { return 300.0; });
    unknown->modality = "OT";  // the file does not say, and nothing reaches down to air
    QVERIFY2(hounsfieldProblem(*unknown).find("not a CT's Hounsfield units") != std::string::npos,
             hounsfieldProblem(*unknown).c_str());
    QVERIFY(densityHardnessScale(*mr, MaterialGrid(*mr)).empty());
    QVERIFY(densityHardnessScale(*labels, MaterialGrid(*labels)).empty());
  }

  void theSegmentsTypicalVoxelKeepsItsHardness() {
    // 60 % trabecular, 40 % cortical: the median is trabecular, which keeps the factor 1.
    auto ct = blockWithCt(10.0, 0.5, [](double x, double, double) { return x < 6.0 ? 400.0 : 1600.0; });
    const MaterialGrid grid(*ct);
    const std::vector<uint8_t> scale = densityHardnessScale(*ct, grid);
    QCOMPARE(scale.size(), grid.voxelCount());
    QCOMPARE(int(scale[grid.geometry().linearIndex(1, 1, 1)]), kDensityScaleOne);
    const int cortical = scale[grid.geometry().linearIndex(18, 1, 1)];
    QCOMPARE(cortical, int(std::lround(densityHardness(1600) / densityHardness(400) * kDensityScaleOne)));
    // The nerve keeps its own hardness whatever its density.
    auto withNerve = test::makeBlock(4.0, 0.5, [](double x, double, double) { return x < 1.0; });
    withNerve->modality = "CT";
    withNerve->image = std::make_shared<Volume>(withNerve->segmentation->geometry(), ScalarType::Int16);
    std::fill_n(withNerve->image->data<int16_t>(), withNerve->image->geometry().voxelCount(), int16_t(1600));
    withNerve->image->data<int16_t>()[0] = -1000;  // a nerve voxel (x < 1 mm) reading as air
    const MaterialGrid g2(*withNerve);
    QCOMPARE(int(densityHardnessScale(*withNerve, g2)[0]), kDensityScaleOne);
  }

  void theDenserHalfNeedsMoreForceAndTimeForTheSameVolume() {
    const double c = 5.0, h = 0.25;
    auto ct = blockWithCt(10.0, h, twoDensities);
    DrillParameters uniform;
    uniform.hardnessFromCt = false;

    // The same feed through both halves: more force in the denser one.
    DrillSimulation fed(*ct);
    fed.setBurr({2.0, BurrType::Cutting});
    const std::vector<Sample> f = feed(fed, -2.0, 8.5, c, 0.8, 4.0);
    const double soft = meanForce(f, 1.5, 4.0), dense = meanForce(f, 6.5, 8.0);
    qInfo("same feed (0.8 mm/s): mean cutting force %.3f N trabecular, %.3f N cortical", soft, dense);
    QVERIFY2(dense > 1.8 * soft && soft > 0.02,
             qPrintable(QString("mean cutting force: trabecular %1 N, cortical %2 N").arg(soft).arg(dense)));

    // The same push through both halves: more time per mm in the denser one.
    DrillSimulation pushed(*ct);
    pushed.setBurr({2.0, BurrType::Cutting});
    const std::vector<Sample> p = push(pushed, -2.0, 8.5, c, 0.25);
    const int softTicks = ticksWithin(p, 1.5, 4.0), denseTicks = ticksWithin(p, 6.0, 8.5);  // 2.5 mm each
    qInfo("same push: %d ms per 2.5 mm trabecular, %d ms cortical", softTicks, denseTicks);
    QVERIFY2(denseTicks > 1.8 * softTicks && softTicks > 0,
             qPrintable(QString("ticks per 2.5 mm: trabecular %1, cortical %2").arg(softTicks).arg(denseTicks)));
    QVERIFY2(p.back().x >= 8.5, qPrintable(QString("the push stopped at %1 mm").arg(p.back().x)));

    // The cavity is the burr's sweep whatever the density: the same volume as a uniform block.
    DrillSimulation flat(*ct, uniform);
    flat.setBurr({2.0, BurrType::Cutting});
    feed(flat, -2.0, 8.5, c, 0.8, 4.0);
    const double a = fed.removedVolumeMm3(), b = flat.removedVolumeMm3();
    qInfo("removed %.2f mm3 with density, %.2f mm3 uniform", a, b);
    QVERIFY2(std::abs(a / b - 1) < 0.02, qPrintable(QString("removed %1 mm3 with density, %2 without").arg(a).arg(b)));
  }

  void anAirCellInsideTheBoneGivesWay() {
    // Cortical bone with an air cell of 2.5 mm radius centred on the stroke at x = 5 mm, all of
    // it labelled bone (a segmentation rarely follows every air cell).
    const double c = 5.0;
    auto ct = blockWithCt(10.0, 0.25, [c](double x, double y, double z) {
      const double dx = x - 5.0, dy = y - c, dz = z - c;
      return dx * dx + dy * dy + dz * dz < 2.5 * 2.5 ? -900.0 : 1600.0;
    });
    DrillSimulation sim(*ct);
    sim.setBurr({2.0, BurrType::Cutting});
    const std::vector<Sample> f = feed(sim, -2.0, 8.5, c, 0.8, 3.0);
    const double bone = meanForce(f, 0.5, 1.5), cell = meanForce(f, 4.5, 5.5);
    qInfo("mean cutting force: %.3f N in the cortex, %.3f N inside the air cell", bone, cell);
    QVERIFY2(cell < 0.25 * bone && bone > 0.05,
             qPrintable(QString("mean cutting force: cortex %1 N, inside the air cell %2 N").arg(bone).arg(cell)));
  }

  void theRealChestCtMakesDenseRibBoneHarder() {
    const std::string dir = std::string(FIVRS_SHARED_DATA_DIR) + "/slicer-segmentation/";
    const LoadResult ctFile = loadDataSource(dir + "CTChest4.nrrd");
    const LoadResult segFile = loadDataSource(dir + "Segmentation.seg.nrrd");
    QVERIFY2(ctFile.ok() && segFile.ok(), (ctFile.error + segFile.error).c_str());
    // The CT with 3D Slicer's segmentation made on it (the same grid), as the editor pairs them.
    Dataset anatomy = *ctFile.datasets.front();
    anatomy.segmentation = segFile.datasets.front()->segmentation;
    QCOMPARE(anatomy.segmentation->geometry().dims, anatomy.geometry().dims);
    QCOMPARE(hounsfieldProblem(anatomy), std::string());
    const MaterialGrid grid(anatomy);
    int ribs = -1;
    for (std::size_t s = 0; s < grid.segments().size(); ++s)
      if (grid.segments()[s].name == "ribs") ribs = int(s);
    QVERIFY(ribs >= 0);
    QCOMPARE(grid.segments()[std::size_t(ribs)].material, TissueMaterial::Bone);
    const std::vector<uint8_t> scale = densityHardnessScale(anatomy, grid);
    QCOMPARE(scale.size(), grid.voxelCount());
    // Among the rib voxels, the harder half is the denser: mean HU of voxels above and below 1.
    const int32_t* hu = anatomy.image->data<int32_t>();
    QCOMPARE(anatomy.image->scalarType(), ScalarType::Int32);
    double harder = 0, softer = 0;
    int nh = 0, ns = 0, typical = 0;
    for (std::size_t v = 0; v < grid.voxelCount(); ++v) {
      if (grid.segmentCodes()[v] != ribs + 1) continue;
      if (scale[v] > kDensityScaleOne) harder += hu[v], ++nh;
      else if (scale[v] < kDensityScaleOne) softer += hu[v], ++ns;
      else ++typical;
    }
    qInfo("ribs: %d voxels harder than typical (mean %.0f HU), %d softer (mean %.0f HU)", nh, harder / std::max(nh, 1), ns,
          softer / std::max(ns, 1));
    QVERIFY2(nh > 50 && ns > 50 && typical > 0, qPrintable(QString("%1 harder, %2 softer, %3 typical").arg(nh).arg(ns).arg(typical)));
    QVERIFY2(harder / nh > softer / ns + 100,
             qPrintable(QString("mean HU: harder rib voxels %1, softer %2").arg(harder / nh).arg(softer / ns)));
    // The lungs are soft tissue: no factor.
    for (std::size_t v = 0; v < grid.voxelCount(); ++v) {
      const int code = grid.segmentCodes()[v];
      if (code && grid.segments()[std::size_t(code - 1)].name == "right lung") QCOMPARE(int(scale[v]), kDensityScaleOne);
    }
  }
};

QTEST_GUILESS_MAIN(TestBoneDensity)
#include "test_bone_density.moc"
