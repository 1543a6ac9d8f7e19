// DICOM SEG through the normal loader (loadDataSource, the "dicom" format): a SEG file alone
// loads as a segmentation (and info lists its segments); a folder holding the real MR series
// and a SEG made on it loads the series with the SEG's segments attached, voxel for voxel; a
// SEG whose frames are on another grid is resampled onto its series with a warning.
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <nlohmann/json.hpp>

#include "SegFixture.h"
#include "io/DataSource.h"
#include "io/DicomSegLoading.h"
#include "io/DatasetWriter.h"
#include "io/InfoJson.h"
#include "io/dicom/DicomReader.h"
#include "io/dicom/DicomScanner.h"
#include "io/dicomseg/DicomSegWriter.h"

using namespace fivrs;
using fivrs::segtest::byName;
using fivrs::segtest::maskOf;
namespace fs = std::filesystem;

namespace {
const std::string kMr = std::string(FIVRS_SHARED_DATA_DIR) + "/dicom-mr-series";
}

class TestDicomSegLoading : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::shared_ptr<Dataset> mr_;
  Segmentation made_;
  std::string segPath_;

  std::string folderWith(const std::string& name, const std::string& seg) {
    const std::string folder = dir_.filePath(QString::fromStdString(name)).toStdString();
    fs::create_directories(folder + "/mr");
    for (const auto& e : fs::directory_iterator(kMr)) fs::copy_file(e.path(), folder + "/mr/" + e.path().filename().string());
    fs::copy_file(seg, folder + "/seg.dcm");
    return folder;
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    const LoadResult r = loadDataSource(kMr);
    QVERIFY2(r.ok(), r.error.c_str());
    mr_ = r.datasets.front();
    QVERIFY(!mr_->segmentation);
    made_ = segtest::makeTestSegmentation(*mr_);
    segPath_ = dir_.filePath("made.seg.dcm").toStdString();
    std::string error;
    QVERIFY2(dicomseg::writeDicomSeg(made_, kMr, segPath_, {}, &error), error.c_str());
  }

  void everyTransferSyntaxFileLoadsAndIsNoSeg() {
    // The SEG check runs on every DICOM file opened: it must never crash on one (DCMTK 3.6.7's
    // loadFileUntilTag did on the deflated file) nor call an image a segmentation.
    const std::string folder = std::string(FIVRS_SHARED_DATA_DIR) + "/dicom-transfer-syntaxes";
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(folder)) {
      if (e.path().extension() != ".dcm") continue;
      ++files;
      QVERIFY2(!isDicomSegPath(e.path().string()), e.path().c_str());
      const LoadResult r = loadDataSource(e.path().string());
      QVERIFY2(r.ok() && !r.datasets.front()->hasSegments(), (e.path().string() + ": " + r.error).c_str());
    }
    QVERIFY(files >= 9);
  }

  void aSegAloneIsASegmentation() {
    const LoadResult r = loadDataSource(segPath_);
    QVERIFY2(r.ok(), r.error.c_str());
    QCOMPARE(r.datasets.size(), std::size_t(1));
    const Dataset& d = *r.datasets.front();
    QCOMPARE(d.modality, std::string("SEG"));
    QVERIFY(d.hasSegments());
    const auto info = nlohmann::json::parse(infoJson(r));
    const auto& segments = info["volumes"][0]["segments"];
    QCOMPARE(int(segments.size()), 3);
    std::vector<std::string> names;
    for (const auto& s : segments) names.push_back(s["name"]);
    std::sort(names.begin(), names.end());
    QCOMPARE(names, (std::vector<std::string>{"band", "box", "bright"}));
    std::size_t boxVoxels = 0;
    for (const auto& s : segments)
      if (s["name"] == "box") boxVoxels = s["voxels"];
    QCOMPARE(boxVoxels, std::size_t(80 * 80 * 8));
  }

  void aFolderGivesTheSeriesWithTheSegments() {
    const LoadResult r = loadDataSource(folderWith("study", segPath_));
    QVERIFY2(r.ok(), r.error.c_str());
    QCOMPARE(r.datasets.size(), std::size_t(1));
    QVERIFY2(r.rejected.empty(), r.rejected.empty() ? "" : r.rejected.front().reason.c_str());
    const Dataset& d = *r.datasets.front();
    QCOMPARE(d.id, mr_->id);
    QVERIFY(d.image->bytes() == mr_->image->bytes());
    QVERIFY(d.segmentation);
    QVERIFY(d.segmentation->geometry().sameGrid(d.geometry()));
    for (const Warning& w : d.warnings) QVERIFY2(w.code != "resampled", w.message.c_str());
    QCOMPARE(int(d.segmentation->segments().size()), 3);
    for (const Segment& s : made_.segments()) {
      const Segment* back = byName(*d.segmentation, s.name);
      QVERIFY2(back, s.name.c_str());
      QVERIFY(maskOf(*d.segmentation, *back) == maskOf(made_, s));
    }
  }

  void savedAsSegNrrdTheCodesBecomeSlicerTags() {
    dicomseg::SegWriteOptions options;
    options.slicerTags["Segment_1"] = "TerminologyEntry:ctx~SCT^123037004^Anatomical Structure~SCT^12738006^Brain~^^~x~^^~^^|";
    const std::string coded = dir_.filePath("coded.dcm").toStdString();
    std::string error;
    QVERIFY2(dicomseg::writeDicomSeg(made_, kMr, coded, options, &error), error.c_str());
    const LoadResult r = loadDataSource(folderWith("coded-study", coded));
    QVERIFY2(r.ok(), r.error.c_str());
    const std::string out = dir_.filePath("coded.seg.nrrd").toStdString();
    QVERIFY2(writeDataset(*r.datasets.front(), out, &error), error.c_str());
    std::ifstream in(out, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const std::string header = text.str().substr(0, text.str().find("\n\n"));
    // "bright" carries the code it was written with, the others the generic Tissue.
    QVERIFY2(header.find("SCT^123037004^Anatomical Structure~SCT^12738006^Brain~") != std::string::npos, header.c_str());
    QVERIFY2(header.find("SCT^85756007^Tissue~SCT^85756007^Tissue~") != std::string::npos, header.c_str());
    const LoadResult again = loadDataSource(out);
    QVERIFY2(again.ok(), again.error.c_str());
    QVERIFY(byName(*again.datasets.front()->segmentation, "box"));
  }

  void theScannerListsASegAsNoImage() {
    // Not an unreadable image (its 1-bit frames fail the image checks): a segmentation.
    const dicom::DicomFile f = dicom::DicomScanner::readHeader(segPath_);
    QVERIFY2(f.ok(), f.error.c_str());
    QVERIFY2(f.notAnImage.find("DICOM SEG") != std::string::npos, f.notAnImage.c_str());
    std::string error;
    const auto series = scanDicomSeries(folderWith("browsed", segPath_), nullptr, {}, &error);
    QVERIFY2(error.empty(), error.c_str());
    QCOMPARE(series.size(), std::size_t(2));
    int segs = 0;
    for (const DicomSeriesInfo& s : series) {
      if (s.seriesUid == mr_->id) continue;
      ++segs;
      QVERIFY(!s.loadable);
      QCOMPARE(s.warnings.size(), std::size_t(1));
      QVERIFY2(s.warnings[0].message.find("SEG object with a segmentation (DICOM SEG)") != std::string::npos,
               s.warnings[0].message.c_str());
    }
    QCOMPARE(segs, 1);
  }

  void aSegOnAnotherGridIsResampled() {
    // The same SEG with its frames 2 % wider apart in-plane: no longer on the series' grid.
    DcmFileFormat ff;
    QVERIFY(ff.loadFile(segPath_.c_str()).good());
    DcmItem* shared = nullptr;
    QVERIFY(ff.getDataset()->findAndGetSequenceItem(DCM_SharedFunctionalGroupsSequence, shared, 0).good());
    DcmItem* measures = nullptr;
    QVERIFY(shared->findAndGetSequenceItem(DCM_PixelMeasuresSequence, measures, 0).good());
    Float64 row = 0, col = 0;
    measures->findAndGetFloat64(DCM_PixelSpacing, row, 0);
    measures->findAndGetFloat64(DCM_PixelSpacing, col, 1);
    QVERIFY(row > 0 && col > 0);
    const std::string spacing = std::to_string(row * 1.02) + "\\" + std::to_string(col * 1.02);
    measures->putAndInsertString(DCM_PixelSpacing, spacing.c_str());
    const std::string wider = dir_.filePath("wider.dcm").toStdString();
    QVERIFY(ff.saveFile(wider.c_str(), EXS_LittleEndianExplicit).good());
    const LoadResult r = loadDataSource(folderWith("wider-study", wider));
    QVERIFY2(r.ok(), r.error.c_str());
    QCOMPARE(r.datasets.size(), std::size_t(1));
    const Dataset& d = *r.datasets.front();
    QVERIFY(d.segmentation);
    QCOMPARE(int(d.segmentation->segments().size()), 3);
    bool resampled = false;
    for (const Warning& w : d.warnings) resampled = resampled || w.code == "resampled";
    QVERIFY(resampled);
    // The box grows by the 2 %: its voxel count is within a few percent of 80x80x8 but not equal.
    const Segment* box = byName(*d.segmentation, "box");
    QVERIFY(box);
    const auto m = maskOf(*d.segmentation, *box);
    const auto count = std::size_t(std::count(m.begin(), m.end(), 1));
    QVERIFY2(count > 80 * 80 * 8 && count < 80 * 80 * 8 * 1.1, std::to_string(count).c_str());
  }
};

QTEST_GUILESS_MAIN(TestDicomSegLoading)
#include "test_dicomseg_loading.moc"
