// Drilling a plain CT (sim/CtMaterials.h): material fraction from air to tissue, classes by
// density with their hardness, the derived segmentation, the table's JSON and its errors, what
// cannot be drilled from densities (MR, 8-bit, values that are not HU), and the real CT of
// ../shared/data/slicer-segmentation (bone and soft tissue where a chest CT has them).
#include <QtTest>

#include <cmath>

#include "io/DataSource.h"
#include "sim/CtMaterials.h"
#include "sim/MaterialGrid.h"

using namespace fivrs;
using namespace fivrs::sim;

namespace {

// A 1 x 1 x N row of voxels with the given HU.
std::shared_ptr<Dataset> row(const std::vector<int16_t>& hu) {
  ImageGeometry g;
  g.dims = {int(hu.size()), 1, 1};
  g.spacing = {0.5, 0.5, 0.5};
  auto d = std::make_shared<Dataset>();
  d->name = "row";
  d->modality = "CT";
  d->image = std::make_shared<Volume>(g, ScalarType::Int16);
  std::copy(hu.begin(), hu.end(), d->image->data<int16_t>());
  return d;
}

int labelOf(const Dataset& d, int i) { return d.segmentation->layer(0).data<uint8_t>()[i]; }
int occupancyOf(const Dataset& d, int i) { return d.occupancy->data<uint8_t>()[i]; }

}  // namespace

class TestCtMaterials : public QObject {
  Q_OBJECT
 private slots:
  void fractionsAndClassesFollowTheDensity() {
    // air, three-quarters air, half, tissue, fat, cancellous, cortical, dense
    const auto ct = row({-1000, -750, -500, 40, -100, 500, 1200, 2400});
    const auto d = drillableFromCt(*ct);
    QVERIFY(d->image == ct->image);  // the CT itself is shown and recorded
    QCOMPARE(labelOf(*d, 0), 0);
    QCOMPARE(labelOf(*d, 1), 0);      // less than half material: air
    QCOMPARE(labelOf(*d, 2), 1);      // exactly half: soft tissue, half full
    QCOMPARE(occupancyOf(*d, 2), 128);
    QCOMPARE(occupancyOf(*d, 3), 255);
    QCOMPARE(labelOf(*d, 4), 1);      // fat is soft tissue, 90 % material
    QCOMPARE(occupancyOf(*d, 4), int(std::lround(0.9 * 255)));
    QCOMPARE(labelOf(*d, 5), 2);
    QCOMPARE(labelOf(*d, 6), 3);
    QCOMPARE(labelOf(*d, 7), 4);
    const auto& segs = d->segmentation->segments();
    QCOMPARE(segs.size(), std::size_t(4));
    for (const Segment& s : segs) QVERIFY(!s.critical);
    QVERIFY(segs[0].hardness < segs[1].hardness && segs[1].hardness < segs[2].hardness && segs[2].hardness < segs[3].hardness);
    QVERIFY2(segs[2].name == "Cortical bone (CT 800 to 1600 HU)", segs[2].name.c_str());
    QVERIFY2(segs[3].name == "Dense bone (otic capsule) (CT 1600+ HU)", segs[3].name.c_str());
    QVERIFY(!d->warnings.empty() && d->warnings.back().code == "ct-materials");

    // The drill sees the same: the grid's hardness per class, partial voxels partly full.
    MaterialGrid grid(*d);
    QCOMPARE(grid.segments()[3].hardness, 1.4);
    QCOMPARE(grid.segments()[0].hardness, 0.35);
    QCOMPARE(int(grid.occupancy()[2]), 128);
    QCOMPARE(int(grid.occupancy()[1]), 0);
  }

  void onlyTheClassesThatOccurBecomeSegments() {
    const auto d = drillableFromCt(*row({-1000, 1000, 1100}));
    QCOMPARE(d->segmentation->segments().size(), std::size_t(1));
    QCOMPARE(d->segmentation->segments()[0].labelValue, 3);
    QCOMPARE(labelOf(*d, 1), 3);
  }

  void tableJsonRoundTripsAndErrorsSayWhichField() {
    const CtMaterialTable t = CtMaterialTable::defaults();
    CtMaterialTable back;
    std::string error;
    QVERIFY2(CtMaterialTable::fromJson(t.toJson(), &back, &error), error.c_str());
    QCOMPARE(back.classes.size(), t.classes.size());
    QCOMPARE(back.classes[2].minHu, 800.0);
    QVERIFY(!CtMaterialTable::fromJson("{", &back, &error));
    QVERIFY2(error.find("not JSON") != std::string::npos, error.c_str());
    QVERIFY(!CtMaterialTable::fromJson(R"({"classes": [{"name": "a", "min_hu": 5}]})", &back, &error));
    QVERIFY2(error.find("hardness") != std::string::npos, error.c_str());
    QVERIFY(!CtMaterialTable::fromJson(R"({"classes": [{"name": "a", "min_hu": 5, "hardness": 1}, {"name": "b", "min_hu": 2, "hardness": 1}]})",
                                       &back, &error));
    QVERIFY2(error.find("'b'") != std::string::npos && error.find("min_hu") != std::string::npos, error.c_str());
    QVERIFY(!CtMaterialTable::fromJson(R"({"air_hu": 0, "tissue_hu": -10})", &back, &error));
    QVERIFY2(error.find("tissue_hu") != std::string::npos, error.c_str());
    // An edited table changes the result: everything above 0 HU is one hard class.
    QVERIFY(CtMaterialTable::fromJson(R"({"classes": [{"name": "Soft", "min_hu": -1000, "hardness": 0.2},
                                                      {"name": "Hard", "min_hu": 0, "hardness": 2.5}]})",
                                      &back, &error));
    const auto d = drillableFromCt(*row({40, 2000}), back);
    QCOMPARE(labelOf(*d, 0), 2);
    QCOMPARE(d->segmentation->segments().back().hardness, 2.5);
  }

  void whatIsNotACtSaysWhy() {
    auto mr = row({0, 500});
    mr->modality = "MR";
    QVERIFY2(ctDrillProblem(*mr).find("MR, not CT") != std::string::npos, ctDrillProblem(*mr).c_str());
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, drillableFromCt(*mr));
    auto unknown = row({0, 100, 200});
    unknown->modality.clear();
    QVERIFY2(ctDrillProblem(*unknown).find("not a CT's Hounsfield units") != std::string::npos, ctDrillProblem(*unknown).c_str());
    auto withAir = row({-1000, 100, 900});
    withAir->modality.clear();
    QCOMPARE(ctDrillProblem(*withAir), std::string());
  }

  void theRealChestCtHasBoneAndSoftTissue() {
    const LoadResult r = loadDataSource(std::string(FIVRS_SHARED_DATA_DIR) + "/slicer-segmentation/CTChest4.nrrd");
    QVERIFY2(r.ok(), r.error.c_str());
    const Dataset& ct = *r.datasets.front();
    QVERIFY(!ct.hasSegments());
    QCOMPARE(ctDrillProblem(ct), std::string());
    const auto d = drillableFromCt(ct);
    const std::vector<std::size_t> counts = d->segmentation->voxelCounts();
    std::size_t soft = 0, bone = 0;
    for (std::size_t s = 0; s < counts.size(); ++s)
      (d->segmentation->segments()[s].labelValue == 1 ? soft : bone) += counts[s];
    const std::size_t n = ct.geometry().voxelCount();
    // A chest: mostly soft tissue and air (lungs, outside), some bone (spine, ribs, sternum).
    QVERIFY2(soft > n / 5 && soft < n * 4 / 5, qPrintable(QString("soft %1 of %2").arg(soft).arg(n)));
    QVERIFY2(bone > n / 1000 && bone < n / 5, qPrintable(QString("bone %1 of %2").arg(bone).arg(n)));
  }
};

QTEST_GUILESS_MAIN(TestCtMaterials)
#include "test_ct_materials.moc"
