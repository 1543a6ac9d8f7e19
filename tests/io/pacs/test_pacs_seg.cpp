// Results go back to the PACS: a segmentation made on the real MR series, saved as .seg.nrrd,
// is sent with `fivrs-cli pacs store FILE.seg.nrrd --reference DICOM` (runPacs, in-process) to a
// real Orthanc holding the series; Orthanc then lists a SEG series beside the MR in the same
// study, and the study retrieved by C-GET loads as the MR series with the same segments, voxel
// for voxel.
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>

#include "app/cli/PacsCommand.h"
#include "io/DataSource.h"
#include "io/DatasetWriter.h"
#include "io/dicomseg/SegFixture.h"
#include "io/pacs/PacsClient.h"
#include "support/DicomTestFiles.h"
#include "support/OrthancServer.h"

using namespace fivrs;
using namespace fivrs::pacs;
using fivrs::segtest::byName;
using fivrs::segtest::maskOf;
namespace fs = std::filesystem;
using test::filesUnder;

namespace {

const std::string kMr = std::string(FIVRS_SHARED_DATA_DIR) + "/dicom-mr-series";

LocalAe ours() {
  LocalAe l;
  l.aeTitle = "FIVRS";
  l.timeoutSeconds = 10;
  return l;
}

}  // namespace

class TestPacsSeg : public QObject {
  Q_OBJECT
  std::unique_ptr<test::OrthancServer> orthanc_;
  QTemporaryDir dir_;
  std::shared_ptr<Dataset> mr_;
  Segmentation made_;
  std::string segNrrd_;

 private slots:
  void initTestCase() {
    if (!test::OrthancServer::installed()) QFAIL("Orthanc is not installed (Debian package orthanc; scripts/install-deps.sh)");
    QVERIFY(dir_.isValid());
    orthanc_ = std::make_unique<test::OrthancServer>();
    QVERIFY2(orthanc_->start(), qPrintable(orthanc_->log()));
    StoreResult sent;
    std::string error;
    QVERIFY2(PacsClient(orthanc_->server(), ours()).store(filesUnder(kMr), &sent, &error), error.c_str());
    QCOMPARE(sent.sent, 20);
    const LoadResult r = loadDataSource(kMr);
    QVERIFY2(r.ok(), r.error.c_str());
    mr_ = r.datasets.front();
    made_ = segtest::makeTestSegmentation(*mr_);
    Dataset withSegments = *mr_;
    withSegments.segmentation = std::make_shared<Segmentation>(made_);
    segNrrd_ = dir_.filePath("mr.seg.nrrd").toStdString();
    QVERIFY2(writeDataset(withSegments, segNrrd_, &error), error.c_str());
  }

  void storeNeedsTheReferenceSeries() {
    QVERIFY(runPacs({"store", segNrrd_, "--server", orthanc_->server().text(), "--aet", "FIVRS"}) != 0);
    // A reference that is not the segmentation's series is refused before anything is sent.
    const std::string other = std::string(FIVRS_SHARED_DATA_DIR) + "/dicom-transfer-syntaxes";
    QVERIFY(runPacs({"store", segNrrd_, "--reference", other, "--server", orthanc_->server().text(), "--aet", "FIVRS"}) != 0);
    std::vector<PacsRecord> found;
    std::string error;
    PacsQuery q;
    q.level = QueryLevel::Series;
    QVERIFY2(PacsClient(orthanc_->server(), ours()).find(q, &found, &error), error.c_str());
    QCOMPARE(found.size(), std::size_t(1));
  }

  void aSegSentBackIsListedAndLoadsAgain() {
    QCOMPARE(runPacs({"store", segNrrd_, "--reference", kMr, "--server", orthanc_->server().text(), "--aet", "FIVRS"}), 0);
    PacsClient client(orthanc_->server(), ours());
    std::vector<PacsRecord> found;
    std::string error;
    PacsQuery q;
    q.level = QueryLevel::Series;
    QVERIFY2(client.find(q, &found, &error), error.c_str());
    QCOMPARE(found.size(), std::size_t(2));
    QCOMPARE(found[0].studyUid, found[1].studyUid);
    int segs = 0, mrs = 0;
    for (const PacsRecord& r : found) {
      segs += r.modality == "SEG";
      mrs += r.modality == "MR" && r.seriesUid == mr_->id;
      if (r.modality == "SEG") QCOMPARE(r.instances, 1);
    }
    QCOMPARE(segs, 1);
    QCOMPARE(mrs, 1);

    QTemporaryDir out;
    RetrieveRequest request;
    request.studyUid = found[0].studyUid;
    request.outFolder = out.path().toStdString();
    const RetrieveResult got = client.retrieve(request);
    QVERIFY2(got.ok, got.error.c_str());
    QCOMPARE(got.files, 21);
    const LoadResult loaded = loadDataSource(request.outFolder);
    QVERIFY2(loaded.ok(), loaded.error.c_str());
    QCOMPARE(loaded.datasets.size(), std::size_t(1));
    QVERIFY(loaded.rejected.empty());
    const Dataset& d = *loaded.datasets.front();
    QCOMPARE(d.id, mr_->id);
    QVERIFY(d.image->bytes() == mr_->image->bytes());
    QVERIFY(d.segmentation);
    QCOMPARE(int(d.segmentation->segments().size()), 3);
    for (const Segment& s : made_.segments()) {
      const Segment* back = byName(*d.segmentation, s.name);
      QVERIFY2(back, s.name.c_str());
      QVERIFY(maskOf(*d.segmentation, *back) == maskOf(made_, s));
      QVERIFY(std::abs(back->color.r - s.color.r) < 0.01 && std::abs(back->color.g - s.color.g) < 0.01 &&
              std::abs(back->color.b - s.color.b) < 0.01);
    }
  }

  void cleanupTestCase() {
    if (orthanc_) orthanc_->stop();
  }
};

QTEST_GUILESS_MAIN(TestPacsSeg)
#include "test_pacs_seg.moc"
