// NIfTI through ITK: the shared ball loads, a written file round-trips geometry and voxels, and
// damaged files get errors naming them.
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>

#include "io/nifti/NiftiStorage.h"
#include "support/SyntheticDataset.h"

using namespace fivrs;

class TestNifti : public QObject {
  Q_OBJECT
 private slots:
  void sharedBallLoads() {
    const std::string p = std::string(FIVRS_SHARED_DATA_DIR) + "/nrrd-encodings/BallBinary30x30x30.nii.gz";
    const LoadResult r = readNifti(p);
    QVERIFY2(r.ok(), r.error.c_str());
    const Dataset& d = *r.datasets[0];
    QCOMPARE(d.geometry().dims, (Index3{30, 30, 30}));
    const auto [lo, hi] = d.image->range();
    QCOMPARE(lo, 0.0);
    QVERIFY(hi > 0);
  }

  void roundTripKeepsLpsGeometryAndVoxels() {
    QTemporaryDir dir;
    auto d = test::makeBoxesDataset({9, 7, 5}, {0.5, 0.75, 2.0});
    ImageGeometry& g = d->image->geometry();
    g.direction = {-1, 0, 0, 0, 0, 1, 0, -1, 0};  // a permuted, flipped grid
    g.origin = {12.5, -30.0, 7.25};
    for (const char* name : {"x.nii", "x.nii.gz"}) {
      const std::string path = dir.filePath(name).toStdString();
      std::string error;
      QVERIFY2(writeNifti(*d->image, path, &error), error.c_str());
      const LoadResult r = readNifti(path);
      QVERIFY2(r.ok(), r.error.c_str());
      const ImageGeometry& b = r.datasets[0]->geometry();
      QVERIFY2(b.sameGrid(g, 1e-5), name);
      QCOMPARE(r.datasets[0]->image->scalarType(), ScalarType::Int16);
      QCOMPARE(r.datasets[0]->image->bytes(), d->image->bytes());
    }
  }

  void damagedFilesGetErrors() {
    QTemporaryDir dir;
    const std::string junk = dir.filePath("junk.nii").toStdString();
    std::ofstream(junk) << "this is not nifti";
    LoadResult r = readNifti(junk);
    QVERIFY(!r.ok());
    QVERIFY2(r.error.find(junk) == 0, r.error.c_str());
    // A valid file cut in half, plain (voxels missing) and compressed (the gzip stream ends early).
    auto d = test::makeBoxesDataset();
    for (const char* ending : {".nii", ".nii.gz"}) {
      const std::string good = dir.filePath(QString("good") + ending).toStdString();
      std::string error;
      QVERIFY(writeNifti(*d->image, good, &error));
      std::ifstream in(good, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), {});
      const std::string cut = dir.filePath(QString("cut") + ending).toStdString();
      std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
      r = readNifti(cut);
      QVERIFY(!r.ok());
      QVERIFY2(r.error.find(cut) == 0 && r.error.find("truncated") != std::string::npos, r.error.c_str());
    }
  }
};

QTEST_GUILESS_MAIN(TestNifti)
#include "test_nifti.moc"
