// NumberOfFrames against the pixel data actually present (issue #16): a header that claims more
// frames than its file carries loads the frames that are there with a `truncated` warning naming
// the file, and never allocates for the frames it only claims; honest multi-frame files load
// exactly, native and encapsulated.
#include <QtTest>

#include "SynthSeries.h"
#include "io/dicom/DicomReader.h"
#include "io/dicom/DicomScanner.h"
#include "test_dicom.h"

using namespace fivrs;
using namespace fivrs::test;

namespace {

// A classic multi-frame file of `present` frames of 8x6 16-bit pixels (frame f holds
// i + 10 j + 100 f) whose NumberOfFrames says `claimed`.
SynthImage multiFrame(int present, const std::string& claimed) {
  SynthImage img;
  img.frames = present;
  img.claimedFrames = claimed;
  return img;
}

// Loads `path`, expecting one volume of `frames` slices, each holding its own frame's pattern.
std::shared_ptr<Dataset> loadsFrames(const std::string& path, int frames, std::string* why) {
  const LoadResult r = readDicom(path, {});
  if (!r.ok() || r.datasets.size() != 1) return *why = describe(r), nullptr;
  const std::shared_ptr<Dataset> ds = r.datasets.front();
  if (ds->geometry().dims != Index3{8, 6, frames}) return *why = "dims: " + describe(r), nullptr;
  for (int k = 0; k < frames; ++k)
    if (!sliceHolds(*ds, k, k)) return *why = "slice " + std::to_string(k) + " does not hold its frame", nullptr;
  return ds;
}

}  // namespace

void TestDicom::frameCountBoundedByPixelData_data() {
  QTest::addColumn<int>("xfer");
  QTest::addColumn<QString>("claimed");
  QTest::newRow("native 1e9") << int(EXS_LittleEndianExplicit) << "1000000000";
  QTest::newRow("native beyond int") << int(EXS_LittleEndianExplicit) << "99999999999";
  QTest::newRow("native 3") << int(EXS_LittleEndianExplicit) << "3";
  QTest::newRow("rle 1e9") << int(EXS_RLELossless) << "1000000000";
  QTest::newRow("rle 3") << int(EXS_RLELossless) << "3";
}

void TestDicom::frameCountBoundedByPixelData() {
  QFETCH(int, xfer);
  QFETCH(QString, claimed);
  const std::string path = dir("claims") + "/claims.dcm";
  std::string error;
  QVERIFY2(test::writeImage(multiFrame(2, claimed.toStdString()), path, xfer, false, &error), error.c_str());

  // The header pass already knows: two frames, and why.
  const dicom::DicomFile f = dicom::DicomScanner::readHeader(path);
  QVERIFY2(f.ok(), f.error.c_str());
  QCOMPARE(f.numberOfFrames, 2);
  QCOMPARE(f.frames.size(), std::size_t(2));
  QVERIFY2(f.framesProblem.find("claims.dcm") != std::string::npos, f.framesProblem.c_str());

  const auto ds = loadsFrames(path, 2, &error);
  QVERIFY2(ds, error.c_str());
  const Warning* w = findWarning(*ds, "truncated");
  QVERIFY2(w, warningCodes(*ds).c_str());
  QVERIFY2(w->message.find("claims.dcm") != std::string::npos, w->message.c_str());
  // What the header said is quoted (saturated at the int range when it does not fit one).
  const std::string said = claimed == "99999999999" ? "2147483647" : claimed.toStdString();
  QVERIFY2(w->message.find("NumberOfFrames is " + said) != std::string::npos, w->message.c_str());
}

void TestDicom::multiFrameLoadsExactly_data() {
  QTest::addColumn<int>("xfer");
  QTest::newRow("native") << int(EXS_LittleEndianExplicit);
  QTest::newRow("big endian") << int(EXS_BigEndianExplicit);
  QTest::newRow("deflated") << int(EXS_DeflatedLittleEndianExplicit);
  QTest::newRow("rle") << int(EXS_RLELossless);
}

void TestDicom::multiFrameLoadsExactly() {
  QFETCH(int, xfer);
  const std::string path = dir("honest") + "/honest.dcm";
  std::string error;
  QVERIFY2(test::writeImage(multiFrame(4, ""), path, xfer, false, &error), error.c_str());
  const dicom::DicomFile f = dicom::DicomScanner::readHeader(path);
  QCOMPARE(f.numberOfFrames, 4);
  QVERIFY2(f.framesProblem.empty(), f.framesProblem.c_str());
  const auto ds = loadsFrames(path, 4, &error);
  QVERIFY2(ds, error.c_str());
  QVERIFY2(!findWarning(*ds, "truncated"), warningCodes(*ds).c_str());
}

void TestDicom::multiFrameWithoutOneFrameRefused() {
  // Half of one frame behind a claim of 1e9: no frame to load, refused by the header pass.
  const std::string d = dir("noframe");
  SynthImage img = multiFrame(1, "1000000000");
  img.pixelCount = img.rows * img.columns / 2;
  QVERIFY(test::writeImage(img, d + "/noframe.dcm"));
  const LoadResult r = readDicom(d + "/noframe.dcm", {});
  QVERIFY(!r.ok());
  QVERIFY2(r.error.find("noframe.dcm") != std::string::npos, r.error.c_str());
  QVERIFY2(r.error.find("NumberOfFrames is 1000000000") != std::string::npos, r.error.c_str());
  // In a folder beside good files it is listed as rejected, the good series still loads.
  writeSeries(d, SynthImage{}, axialStack(3, 1.0));
  const LoadResult folder = readDicom(d, {});
  QVERIFY2(folder.ok() && folder.datasets.size() == 1, describe(folder).c_str());
  QVERIFY2(findRejected(folder, "noframe.dcm"), describe(folder).c_str());
}

void TestDicom::enhancedClaimsMoreFramesThanData() {
  // Five per-frame groups and NumberOfFrames 5, but pixel data for three frames.
  const std::string d = dir("enhanced-short");
  SynthImage img;
  img.pixelCount = 3L * img.rows * img.columns;
  std::string error;
  QVERIFY2(test::writeEnhancedMr(img, axialStack(5, 1.5), d + "/short.dcm", &error), error.c_str());
  const auto ds = loadsFrames(d + "/short.dcm", 3, &error);
  QVERIFY2(ds, error.c_str());
  const Warning* w = findWarning(*ds, "truncated");
  QVERIFY2(w && w->message.find("short.dcm") != std::string::npos, warningCodes(*ds).c_str());
}
