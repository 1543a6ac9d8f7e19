// Expert references from recordings whose removed voxels are known: the fractions (an undone
// voxel does not count), recordings of another anatomy or grid refused by name, the float32 NRRD
// written and read back on an oblique grid, files that are not references refused, and the final
// product's closest approach taken from the recorded critical distances (or left out, said so).
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>

#include "io/DatasetWriter.h"
#include "io/replay/ExpertReference.h"
#include "io/replay/ReplayCarving.h"

using namespace fivrs;
using namespace fivrs::recording;

namespace {

// 6 x 5 x 4 voxels of 0.5 x 0.5 x 1 mm, turned 90 degrees about S and moved: the NRRD must keep
// the directions and the origin, not only the sizes.
ImageGeometry obliqueGrid() {
  ImageGeometry g;
  g.dims = {6, 5, 4};
  g.spacing = {0.5, 0.5, 1.0};
  g.origin = {-12.25, 3.5, 40.125};
  g.direction = {0, -1, 0, 1, 0, 0, 0, 0, 1};
  return g;
}

Recording recordingOn(const ImageGeometry& g, const std::string& sha = "ab12cd34ef56ab12cd34ef56") {
  Recording r;
  r.meta.anatomy = "block.seg.nrrd";
  r.meta.anatomySha256 = sha;
  r.meta.geometry = g;
  r.meta.segments = {{1, 0, "Bone", {1, 1, 1}, false}, {2, 0, "Facial nerve", {1, 1, 0}, true},
                     {3, 0, "Sigmoid sinus", {0, 0, 1}, true}};
  return r;
}

void remove(Recording& r, const std::vector<Index3>& voxels) {
  for (const Index3& v : voxels) {
    sim::VoxelRemoval x;
    x.time = double(r.removals.size()) * 0.01;
    x.i = v[0], x.j = v[1], x.k = v[2];
    x.eventIndex = r.removals.size();
    r.removals.push_back(x);
  }
}

}  // namespace

class TestExpertReference : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::string path(const char* name) { return (dir_.path() + "/" + name).toStdString(); }

 private slots:
  void fractionsOfThreeRecordings() {
    const ImageGeometry g = obliqueGrid();
    Recording a = recordingOn(g), b = recordingOn(g), c = recordingOn(g);
    remove(a, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
    remove(b, {{1, 0, 0}, {2, 0, 0}, {5, 4, 3}});
    // c removes (2,0,0) and (3,0,0), then an undo gives (3,0,0) back: it counts as not removed.
    remove(c, {{2, 0, 0}, {3, 0, 0}});
    sim::VoxelRestoration undo;
    undo.time = 1.0;
    undo.i = 3;
    undo.removalsBefore = 2;
    c.restorations.push_back(undo);
    ExpertReferenceBuilder builder;
    builder.add(a, "a");
    builder.add(b, "b");
    builder.add(c, "c");
    QCOMPARE(builder.sessions(), std::size_t(3));
    const auto ref = builder.reference();
    QCOMPARE(ref->scalarType(), ScalarType::Float32);
    QVERIFY(ref->geometry().sameGrid(g, 0));
    const float* f = ref->data<float>();
    std::size_t nonZero = 0;
    for (std::size_t n = 0; n < ref->voxelCount(); ++n) nonZero += f[n] != 0;
    QCOMPARE(nonZero, std::size_t(4));
    QCOMPARE(f[g.linearIndex(0, 0, 0)], 1.0f / 3);
    QCOMPARE(f[g.linearIndex(1, 0, 0)], 2.0f / 3);
    QCOMPARE(f[g.linearIndex(2, 0, 0)], 1.0f);
    QCOMPARE(f[g.linearIndex(3, 0, 0)], 0.0f);
    QCOMPARE(f[g.linearIndex(5, 4, 3)], 1.0f / 3);
  }

  void anotherAnatomyOrGridIsRefusedByName() {
    const ImageGeometry g = obliqueGrid();
    ExpertReferenceBuilder builder;
    builder.add(recordingOn(g), "/data/expert1");
    try {
      builder.add(recordingOn(g, "ffff0000ffff0000"), "/data/other-anatomy");
      QFAIL("a recording of another anatomy was accepted");
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      QVERIFY2(what.rfind("/data/other-anatomy:", 0) == 0, e.what());
      QVERIFY2(what.find("/data/expert1") != std::string::npos, e.what());
    }
    ImageGeometry moved = g;
    moved.origin[0] += 1.0;
    try {
      builder.add(recordingOn(moved), "/data/moved-grid");
      QFAIL("a recording on another grid was accepted");
    } catch (const std::runtime_error& e) {
      QVERIFY2(std::string(e.what()).rfind("/data/moved-grid: recorded on a grid", 0) == 0, e.what());
    }
    QCOMPARE(builder.sessions(), std::size_t(1));
    QVERIFY_THROWS_EXCEPTION(std::logic_error, ExpertReferenceBuilder().reference());
  }

  void writtenAndReadBackAsFloat32Nrrd() {
    const ImageGeometry g = obliqueGrid();
    Recording a = recordingOn(g), b = recordingOn(g);
    remove(a, {{0, 0, 0}, {4, 3, 2}});
    remove(b, {{4, 3, 2}});
    ExpertReferenceBuilder builder;
    builder.add(a, "a");
    builder.add(b, "b");
    const auto ref = builder.reference();
    std::string error;
    QVERIFY2(saveExpertReference(ref, path("expert.nrrd"), &error), error.c_str());
    const auto back = loadExpertReference(path("expert.nrrd"));
    QCOMPARE(back->scalarType(), ScalarType::Float32);
    QVERIFY(back->geometry().sameGrid(g, 1e-9));
    QVERIFY(back->bytes() == ref->bytes());
    // Only a plain .nrrd.
    QVERIFY(!saveExpertReference(ref, path("expert.seg.nrrd"), &error));
    QVERIFY2(error.find("plain .nrrd") != std::string::npos, error.c_str());
    QVERIFY(!saveExpertReference(ref, path("expert.nii.gz"), &error));
  }

  void filesThatAreNotReferencesAreRefused() {
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, loadExpertReference(path("missing.nrrd")));
    const ImageGeometry g = obliqueGrid();
    Dataset labels;
    labels.name = "labels";
    labels.image = std::make_shared<Volume>(g, ScalarType::UInt8);
    std::string error;
    QVERIFY2(writeDataset(labels, path("labels.nrrd"), &error), error.c_str());
    try {
      loadExpertReference(path("labels.nrrd"));
      QFAIL("a uint8 volume was taken for a reference");
    } catch (const std::runtime_error& e) {
      QVERIFY2(std::string(e.what()).find("not an expert reference (its voxels are uint8") != std::string::npos, e.what());
    }
    Dataset big = labels;
    big.image = std::make_shared<Volume>(g, ScalarType::Float32);
    big.image->data<float>()[7] = 1.5f;
    QVERIFY2(writeDataset(big, path("big.nrrd"), &error), error.c_str());
    try {
      loadExpertReference(path("big.nrrd"));
      QFAIL("a fraction of 1.5 was accepted");
    } catch (const std::runtime_error& e) {
      QVERIFY2(std::string(e.what()).find("voxel 7 holds 1.5") != std::string::npos, e.what());
    }
  }

  void finalProductTakesTheRecordedClosestApproach() {
    const ImageGeometry g = obliqueGrid();
    Recording expert = recordingOn(g);
    remove(expert, {{0, 0, 0}, {1, 0, 0}});
    ExpertReferenceBuilder builder;
    builder.add(expert, "expert");
    const auto ref = builder.reference();

    Recording trainee = recordingOn(g);
    remove(trainee, {{1, 0, 0}, {2, 0, 0}});
    trainee.criticalDistance.segments = {"Facial nerve"};  // the sinus was never measured
    const double inf = std::numeric_limits<double>::infinity();
    trainee.criticalDistance.time = {0.0, 0.1, 0.2, 0.3};
    trainee.criticalDistance.distanceMm = {float(inf), 2.5f, 0.75f, 1.0f};
    const sim::FinalProductScore s = finalProductOf(trainee, *ref, "expert.nrrd");
    QCOMPARE(s.dice, 0.5);
    QCOMPARE(s.removedOutsideMm3, 0.25);
    QCOMPARE(s.expertVolumeMm3, 0.5);
    QCOMPARE(s.closestCriticalMm.size(), std::size_t(1));
    QCOMPARE(s.closestCriticalMm[0].first, std::string("Facial nerve"));
    QCOMPARE(s.closestCriticalMm[0].second, 0.75);
    QCOMPARE(s.notes.size(), std::size_t(1));
    QVERIFY2(s.notes[0].rfind("Sigmoid sinus: left out", 0) == 0, s.notes[0].c_str());

    // Without the group, no structure has a closest approach, and the note says why.
    trainee.criticalDistance = {};
    const sim::FinalProductScore old = finalProductOf(trainee, *ref, "expert.nrrd");
    QVERIFY(old.closestCriticalMm.empty());
    QCOMPARE(old.notes.size(), std::size_t(2));
    QVERIFY2(old.notes[0].find("no critical_distance group") != std::string::npos, old.notes[0].c_str());

    ImageGeometry other = g;
    other.dims[2] = 5;
    try {
      finalProductOf(recordingOn(other), *ref, "expert.nrrd");
      QFAIL("a reference on another grid was accepted");
    } catch (const std::runtime_error& e) {
      QVERIFY2(std::string(e.what()).rfind("expert.nrrd: the reference lies on a grid of 6x5x4", 0) == 0, e.what());
    }
  }
};

QTEST_GUILESS_MAIN(TestExpertReference)
#include "test_expert_reference.moc"
