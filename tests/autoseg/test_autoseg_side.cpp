// The side of a temporal bone from its anatomy (autoseg/SideFinder.h) on real segmentations:
// the procedural demo is a right ear in a true LPS frame and must read right; RT138 of the FIVRS
// simulator must read a definite side and its mirror image the other one. (Which side RT138's
// PNG frame reads is not checked: ADF stacks have no patient frame, see SideFinder.h; LT143 has
// no labels.json, so alone its structures have no names to find.)
#include <QtTest>

#include "autoseg/SideFinder.h"
#include "io/DataSource.h"

namespace as = fivrs::autoseg;

class TestAutosegSide : public QObject {
  Q_OBJECT
 private slots:
  void demoIsARightEar();
  void mirroredAnatomyReadsTheOtherSide();
  void missingStructuresGiveUnknown();
};

namespace {

as::Side sideOf(const std::string& path) {
  const auto r = fivrs::loadDataSource(path);
  if (!r.ok() || !r.datasets.front()->segmentation) qFatal("cannot load %s: %s", path.c_str(), r.error.c_str());
  return as::findSide(*r.datasets.front()->segmentation);
}

}  // namespace

void TestAutosegSide::demoIsARightEar() { QCOMPARE(as::sideName(sideOf("demo:temporal-bone?spacing=0.4")), "right"); }

void TestAutosegSide::mirroredAnatomyReadsTheOtherSide() {
  const auto r = fivrs::loadDataSource(std::string(FIVRS_SHARED_DATA_DIR) + "/fivrs-anatomies/ADF/volume_256_RT138.yaml");
  QVERIFY2(r.ok(), r.error.c_str());
  fivrs::Segmentation seg = *r.datasets.front()->segmentation;
  const as::Side side = as::findSide(seg);
  QVERIFY(side != as::Side::Unknown);
  // Mirror the labels along j (rows): the same anatomy, the other hand.
  const fivrs::ImageGeometry& g = seg.geometry();
  uint8_t* v = seg.layer(0).data<uint8_t>();
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1] / 2; ++j)
      for (int i = 0; i < g.dims[0]; ++i)
        std::swap(v[g.linearIndex(i, j, k)], v[g.linearIndex(i, g.dims[1] - 1 - j, k)]);
  const as::Side mirrored = as::findSide(seg);
  qInfo("RT138 reads %s in its PNG frame, mirrored %s", as::sideName(side), as::sideName(mirrored));
  QVERIFY(mirrored != as::Side::Unknown);
  QVERIFY(mirrored != side);
}

void TestAutosegSide::missingStructuresGiveUnknown() {
  fivrs::ImageGeometry g;
  g.dims = {4, 4, 4};
  fivrs::Segmentation s(g, 1);
  fivrs::Segment bone;
  bone.name = "Bone";
  s.segments() = {bone};
  s.layer(0).data<uint8_t>()[0] = 1;
  QCOMPARE(as::findSide(s), as::Side::Unknown);
}

QTEST_GUILESS_MAIN(TestAutosegSide)
#include "test_autoseg_side.moc"
