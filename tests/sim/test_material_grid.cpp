// The drill's per-segment material comes from the segment: its material's hardness, or the
// hardness the user or a file set. On the real ear3 anatomy the nerves the substring guess made
// otic capsule (1.4) are soft, and the bone is harder than any nerve.
#include <QtTest>

#include "io/adf/AdfStorage.h"
#include "sim/MaterialGrid.h"
#include "support/SyntheticDataset.h"

using namespace fivrs;
using namespace fivrs::sim;

namespace {
const SegmentMaterial* named(const MaterialGrid& g, const std::string& name) {
  for (const SegmentMaterial& m : g.segments())
    if (m.name == name) return &m;
  return nullptr;
}
}  // namespace

class TestMaterialGrid : public QObject {
  Q_OBJECT
 private slots:
  void ear3NervesAreSoftAndTheOticCapsuleHard() {
    const LoadResult r = readAdf(std::string(FIVRS_SHARED_DATA_DIR) + "/fivrs-ear3-171/ADF/volume_171.yaml");
    QVERIFY2(r.ok(), r.error.c_str());
    const MaterialGrid grid(*r.datasets[0]);
    for (const char* nerve : {"Cochlear_Nerve", "Superior_Vestibular_Nerve", "Inferior_Vestibular_Nerve", "Facial_Nerve",
                              "Chorda_Tympani"}) {
      const SegmentMaterial* m = named(grid, nerve);
      QVERIFY2(m && m->material == TissueMaterial::Nerve && m->critical, nerve);
      QCOMPARE(m->hardness, defaultHardness(TissueMaterial::Nerve));
      QVERIFY(m->hardness < named(grid, "Bone")->hardness);
    }
    QCOMPARE(named(grid, "Bone")->hardness, 1.0);
    QCOMPARE(named(grid, "Bony_Labyrinth")->hardness, defaultHardness(TissueMaterial::OticCapsule));
    QCOMPARE(named(grid, "ICA")->hardness, defaultHardness(TissueMaterial::Vessel));
  }

  void theSegmentsOwnHardnessIsWhatTheDrillUses() {
    auto d = test::makeBoxesDataset();
    d->segmentation->segments()[0].hardness = 2.5;     // set by the user or a file
    setTissueMaterial(d->segmentation->segments()[1], TissueMaterial::Air);
    MaterialGrid grid(*d);
    QCOMPARE(grid.segments()[0].hardness, 2.5);
    QVERIFY(grid.segments()[1].material == TissueMaterial::Air);
    QCOMPARE(grid.segments()[1].hardness, defaultHardness(TissueMaterial::Air));
    // A hardness that would make removal free falls back to the material's.
    d->segmentation->segments()[0].hardness = 0.0;
    QCOMPARE(MaterialGrid(*d).segments()[0].hardness, defaultHardness(TissueMaterial::Bone));
  }
};

QTEST_APPLESS_MAIN(TestMaterialGrid)
#include "test_material_grid.moc"
