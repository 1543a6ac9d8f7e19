// The DICOM reader on synthetic series written here with DCMTK: each test sets one property
// (file order, gaps, tilt, encodings, rescale, broken files...) and checks voxels and warnings.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcxfer.h>

#include "DicomTestWriter.h"
#include "io/dicom/DicomReader.h"
#include "test_dicom.h"

using namespace fivrs;
using fivrs::test::SynthImage;

namespace {

// Writes one single-frame file per position; pixel (i, j) of the slice at positions[k] holds
// i + 10 j + 100 k, so the voxels show which position a slice came from.
void writeSeries(const std::string& dir, SynthImage img, const std::vector<std::array<double, 3>>& positions,
                 int xfer = EXS_LittleEndianExplicit, const std::string& prefix = "img") {
  for (std::size_t k = 0; k < positions.size(); ++k) {
    img.position = positions[k];
    img.instanceNumber = static_cast<int>(k + 1);
    const int kk = static_cast<int>(k);
    img.value = [kk](int i, int j, int) { return i + 10 * j + 100 * kk; };
    std::string error;
    QVERIFY2(test::writeImage(img, dir + "/" + prefix + std::to_string(k) + ".dcm", xfer, false, &error), error.c_str());
  }
}

std::vector<std::array<double, 3>> axialStack(int n, double step, double z0 = 0) {
  std::vector<std::array<double, 3>> p;
  for (int k = 0; k < n; ++k) p.push_back({-2.0, 3.0, z0 + k * step});
  return p;
}

// Whether slice k of d holds the pattern of source position `source`.
bool sliceHolds(const Dataset& d, int k, int source) {
  const ImageGeometry& g = d.geometry();
  for (int j = 0; j < g.dims[1]; ++j)
    for (int i = 0; i < g.dims[0]; ++i)
      if (d.image->valueAt(i, j, k) != i + 10 * j + 100 * source) return false;
  return true;
}

const RejectedInput* findRejected(const LoadResult& r, const std::string& needle) {
  for (const RejectedInput& x : r.rejected)
    if (x.reason.find(needle) != std::string::npos || x.id.find(needle) != std::string::npos) return &x;
  return nullptr;
}

}  // namespace

void TestDicom::sortsByPositionNotInstanceNumber() {
  const std::string d = dir("shuffled");
  SynthImage img;
  const std::vector<int> fileOrder{3, 0, 5, 1, 4, 2};  // file name order != position order
  const std::vector<int> instance{7, 2, 9, 1, 4, 3};   // InstanceNumber unrelated to position
  for (int k = 0; k < 6; ++k) {
    img.position = {-2.0, 3.0, 10 + 2.5 * k};
    img.instanceNumber = instance[static_cast<std::size_t>(k)];
    img.value = [k](int i, int j, int) { return i + 10 * j + 100 * k; };
    QVERIFY(test::writeImage(img, d + "/f" + std::to_string(fileOrder[static_cast<std::size_t>(k)]) + ".dcm"));
  }
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok() && r.datasets.size() == 1, describe(r).c_str());
  const Dataset& ds = *r.datasets.front();
  QCOMPARE(ds.geometry().dims, (Index3{8, 6, 6}));
  QCOMPARE(ds.geometry().spacing, (Vec3{0.7, 0.5, 2.5}));  // never SliceThickness (99)
  QCOMPARE(ds.geometry().origin, (Vec3{-2.0, 3.0, 10.0}));
  QCOMPARE(ds.geometry().direction, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
  for (int k = 0; k < 6; ++k) QVERIFY2(sliceHolds(ds, k, k), std::to_string(k).c_str());
  QVERIFY2(ds.warnings.empty(), warningCodes(ds).c_str());
  QCOMPARE(ds.image->scalarType(), ScalarType::Int16);
}

void TestDicom::missingSlicesKeepPositions() {
  const std::string d = dir("gap");
  writeSeries(d, {}, {{0, 0, 0}, {0, 0, 1.5}, {0, 0, 3}, {0, 0, 6}, {0, 0, 7.5}});
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok() && r.datasets.size() == 1, describe(r).c_str());
  const Dataset& ds = *r.datasets.front();
  QCOMPARE(ds.geometry().dims[2], 6);
  QVERIFY(std::abs(ds.geometry().spacing[2] - 1.5) < 1e-9);
  QVERIFY2(findWarning(ds, "missing-slices"), warningCodes(ds).c_str());
  QVERIFY(!findWarning(ds, "irregular-spacing"));
  QVERIFY(sliceHolds(ds, 2, 2) && sliceHolds(ds, 4, 3) && sliceHolds(ds, 5, 4));
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 8; ++i) QCOMPARE(ds.image->valueAt(i, j, 3), 0.0);  // filled with the minimum
}

void TestDicom::gantryTiltIsCorrectedNotOblique() {
  const std::string d = dir("tilt");
  SynthImage img;
  img.rows = 24;
  img.pixelSpacing = {0.5, 0.5};
  const double tilt = 15.0 * 3.14159265358979 / 180.0, step = 2.0;
  for (int k = 0; k < 6; ++k) {
    const double y0 = -k * step * std::tan(tilt);  // the table advances, the gantry is tilted
    img.position = {0, y0, k * step};
    img.instanceNumber = k + 1;
    img.value = [y0](int, int j, int) { return std::lround(100 * (y0 + 0.5 * j)); };  // 100 x physical y
    QVERIFY(test::writeImage(img, d + "/s" + std::to_string(k) + ".dcm"));
  }
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok() && r.datasets.size() == 1, describe(r).c_str());
  const Dataset& ds = *r.datasets.front();
  QVERIFY2(findWarning(ds, "gantry-tilt"), warningCodes(ds).c_str());
  QVERIFY2(!findWarning(ds, "oblique"), warningCodes(ds).c_str());
  QVERIFY(std::abs(ds.geometry().spacing[2] - step) < 1e-9);
  QCOMPARE(ds.geometry().direction, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
  // After the shear correction every slice shows the same physical y at the same row.
  for (int k = 0; k < 6; ++k) {
    const int lastValidRow = static_cast<int>(23 - std::ceil(k * step * std::tan(tilt) / 0.5));
    for (int j = 0; j <= lastValidRow; ++j) {
      const double expected = 100 * (0.5 * j);
      QVERIFY2(std::abs(ds.image->valueAt(3, j, k) - expected) <= 1.0,
               (std::to_string(k) + "," + std::to_string(j) + ": " + std::to_string(ds.image->valueAt(3, j, k))).c_str());
    }
  }
}

void TestDicom::twoSeriesInOneFolder() {
  const std::string d = dir("two");
  SynthImage a, b;
  b.seriesUid = a.seriesUid + ".2";
  b.seriesNumber = "4";
  b.seriesDescription = "SECOND";
  writeSeries(d, a, axialStack(3, 1.0), EXS_LittleEndianExplicit, "a");
  writeSeries(d, b, axialStack(4, 2.0), EXS_LittleEndianExplicit, "b");
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok() && r.datasets.size() == 2, describe(r).c_str());
  QCOMPARE(r.datasets[0]->id, a.seriesUid);
  QCOMPARE(r.datasets[0]->geometry().dims[2], 3);
  QCOMPARE(r.datasets[1]->id, b.seriesUid);
  QCOMPARE(r.datasets[1]->geometry().dims[2], 4);
  QCOMPARE(r.datasets[1]->name, std::string("SECOND"));
}

void TestDicom::mixedOrientationsSplit() {
  const std::string d = dir("mixed");
  SynthImage img;
  writeSeries(d, img, axialStack(4, 1.0), EXS_LittleEndianExplicit, "ax");
  img.orientation = {1, 0, 0, 0, 0, -1};  // coronal: normal = row x column = +y
  writeSeries(d, img, {{0, 0, 0}, {0, -1, 0}, {0, -2, 0}}, EXS_LittleEndianExplicit, "cor");
  img.orientation = {0, 1, 0, 0, 0, -1};  // one sagittal localizer
  writeSeries(d, img, {{0, 0, 0}}, EXS_LittleEndianExplicit, "sag");
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok() && r.datasets.size() == 2, describe(r).c_str());
  QCOMPARE(r.datasets[0]->id, img.seriesUid + "#1");
  QCOMPARE(r.datasets[1]->id, img.seriesUid + "#2");
  QCOMPARE(r.datasets[0]->geometry().dims[2], 4);
  QCOMPARE(r.datasets[1]->geometry().dims[2], 3);
  for (const auto& ds : r.datasets) QVERIFY2(findWarning(*ds, "mixed-series"), warningCodes(*ds).c_str());
  QCOMPARE(r.rejected.size(), std::size_t(1));
  QCOMPARE(r.rejected[0].files, 1);
  // Coronal slices sort along their own normal (+y): (0,-2,0) first, written last.
  const Dataset& cor = *r.datasets[1];
  QCOMPARE(cor.geometry().origin, (Vec3{0, -2, 0}));
  QVERIFY(sliceHolds(cor, 0, 2) && sliceHolds(cor, 2, 0));
}

void TestDicom::radialSetRejected() {
  // Six single slices rotating about the S axis (a radial acquisition): no volume.
  const std::string d = dir("radial");
  SynthImage img;
  for (int k = 0; k < 6; ++k) {
    const double a = k * 3.14159265358979 / 6;
    img.orientation = {std::cos(a), std::sin(a), 0, 0, 0, -1};
    writeSeries(d, img, {{0, 0, 0}}, EXS_LittleEndianExplicit, "r" + std::to_string(k) + "_");
  }
  const LoadResult r = readDicom(d, {});
  QVERIFY2(!r.ok() && r.datasets.empty(), describe(r).c_str());
  QCOMPARE(r.rejected.size(), std::size_t(1));
  QCOMPARE(r.rejected[0].files, 6);
  QVERIFY2(r.error.find("radial") != std::string::npos, r.error.c_str());
}

void TestDicom::duplicatePositionKeptOnce() {
  const std::string d = dir("dup");
  SynthImage img;
  writeSeries(d, img, axialStack(5, 1.0));
  img.position = axialStack(5, 1.0)[2];
  img.instanceNumber = 99;
  img.value = [](int, int, int) { return 9999; };
  QVERIFY(test::writeImage(img, d + "/zz_duplicate.dcm"));
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok() && r.datasets.size() == 1, describe(r).c_str());
  const Dataset& ds = *r.datasets.front();
  QCOMPARE(ds.geometry().dims[2], 5);
  QVERIFY2(findWarning(ds, "duplicate-position"), warningCodes(ds).c_str());
  QVERIFY(findWarning(ds, "duplicate-position")->message.find("zz_duplicate.dcm") != std::string::npos);
  QVERIFY(sliceHolds(ds, 2, 2));
}

void TestDicom::multiEchoSplitsByEcho() {
  const std::string d = dir("echo");
  SynthImage img;
  img.sopClassUid = "1.2.840.10008.5.1.4.1.1.4";
  img.modality = "MR";
  img.echoNumber = "1";
  writeSeries(d, img, axialStack(4, 3.0), EXS_LittleEndianExplicit, "e1_");
  img.echoNumber = "2";
  writeSeries(d, img, axialStack(4, 3.0), EXS_LittleEndianExplicit, "e2_");
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok() && r.datasets.size() == 2, describe(r).c_str());
  for (const auto& ds : r.datasets) {
    QCOMPARE(ds->geometry().dims[2], 4);
    QVERIFY2(findWarning(*ds, "mixed-series"), warningCodes(*ds).c_str());
    QVERIFY(!findWarning(*ds, "duplicate-position"));
  }
}

void TestDicom::bigEndianAndDeflatedEqualLittleEndian() {
  SynthImage img;
  img.rows = 9;
  img.columns = 7;
  std::vector<std::vector<uint8_t>> voxels;
  for (int xfer : {EXS_LittleEndianExplicit, EXS_BigEndianExplicit, EXS_DeflatedLittleEndianExplicit,
                   EXS_LittleEndianImplicit}) {
    const std::string d = dir(("xfer" + std::to_string(xfer)).c_str());
    for (int k = 0; k < 3; ++k) {
      img.position = {0, 0, 2.0 * k};
      img.value = [k](int i, int j, int) { return (i - 3) * 1000 - j * 7 + k; };  // negative values too
      std::string error;
      QVERIFY2(test::writeImage(img, d + "/i" + std::to_string(k) + ".dcm", xfer, false, &error), error.c_str());
    }
    const LoadResult r = readDicom(d, {});
    QVERIFY2(r.ok() && r.datasets.size() == 1, describe(r).c_str());
    QCOMPARE(r.datasets.front()->image->valueAt(0, 0, 0), -3000.0);
    QCOMPARE(r.datasets.front()->image->valueAt(6, 8, 2), 3000.0 - 56 + 2);
    voxels.push_back(r.datasets.front()->image->bytes());
  }
  for (std::size_t i = 1; i < voxels.size(); ++i) QVERIFY(voxels[i] == voxels[0]);
}

void TestDicom::fileWithoutMetaHeader() {
  const std::string d = dir("bare");
  SynthImage img;
  for (int xfer : {EXS_LittleEndianImplicit, EXS_LittleEndianExplicit}) {
    const std::string path = d + "/BARE" + std::to_string(xfer);  // no extension either
    QVERIFY(test::writeImage(img, path, xfer, true));
    std::ifstream in(path, std::ios::binary);
    char head[132] = {};
    in.read(head, sizeof head);
    QVERIFY(std::string(head + 128, 4) != "DICM");
    QVERIFY(looksLikeDicom(path));
    const LoadResult r = readDicom(path, {});
    QVERIFY2(r.ok(), describe(r).c_str());
    QVERIFY(sliceHolds(*r.datasets.front(), 0, 0));
  }
}

void TestDicom::rescaleToHounsfield() {
  for (bool wideSigned : {false, true}) {
    const std::string d = dir(wideSigned ? "hu16" : "hu12");
    SynthImage img;
    img.isSigned = wideSigned;
    img.bitsStored = wideSigned ? 16 : 12;
    img.writeRescale = true;
    img.intercept = -1024;
    writeSeries(d, img, axialStack(3, 1.25));
    const LoadResult r = readDicom(d, {});
    QVERIFY2(r.ok(), describe(r).c_str());
    const Dataset& ds = *r.datasets.front();
    QCOMPARE(ds.image->scalarType(), ScalarType::Int16);
    QVERIFY2(findWarning(ds, "rescaled"), warningCodes(ds).c_str());
    QVERIFY(findWarning(ds, "rescaled")->message.find("HU") != std::string::npos);
    QCOMPARE(ds.image->valueAt(5, 4, 2), 5 + 40 + 200 - 1024.0);
    QCOMPARE(ds.image->valueAt(0, 0, 0), -1024.0);
  }
}

void TestDicom::rescaleFractionalGivesFloat() {
  const std::string d = dir("frac");
  SynthImage img;
  img.writeRescale = true;
  img.slope = 0.25;
  img.intercept = -10;
  writeSeries(d, img, axialStack(2, 1.0));
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok(), describe(r).c_str());
  const Dataset& ds = *r.datasets.front();
  QCOMPARE(ds.image->scalarType(), ScalarType::Float32);
  QCOMPARE(ds.image->valueAt(3, 2, 1), (3 + 20 + 100) * 0.25 - 10);
}

void TestDicom::withoutPixelDataRejected() {
  const std::string d = dir("nopix");
  SynthImage img;
  writeSeries(d, img, axialStack(3, 1.0));
  SynthImage empty;
  empty.seriesUid += ".77";
  empty.pixelData = false;
  QVERIFY(test::writeImage(empty, d + "/nopixels.dcm"));
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok() && r.datasets.size() == 1, describe(r).c_str());
  QVERIFY2(findRejected(r, "no pixel data"), describe(r).c_str());
  const LoadResult alone = readDicom(d + "/nopixels.dcm", {});
  QVERIFY(!alone.ok());
  QVERIFY2(alone.error.find("no pixel data") != std::string::npos, alone.error.c_str());
}

void TestDicom::reportRejected() {
  const std::string d = dir("sr");
  SynthImage img;
  writeSeries(d, img, axialStack(3, 1.0));
  QVERIFY(test::writeTextReport(img.seriesUid + ".99", d + "/report.dcm"));
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok() && r.datasets.size() == 1, describe(r).c_str());
  const RejectedInput* x = findRejected(r, "SR");
  QVERIFY2(x && x->files == 1, describe(r).c_str());
  QVERIFY(!readDicom(d + "/report.dcm", {}).ok());
}

void TestDicom::truncatedPixelData() {
  const std::string d = dir("shortpix");
  SynthImage img;
  for (int k = 0; k < 3; ++k) {
    img.position = {0, 0, 1.0 * k};
    img.value = [k](int i, int j, int) { return i + 10 * j + 100 * k; };
    img.pixelCount = k == 1 ? img.rows * img.columns / 2 : -1;
    QVERIFY(test::writeImage(img, d + "/p" + std::to_string(k) + ".dcm"));
  }
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok() && r.datasets.size() == 1, describe(r).c_str());
  const Dataset& ds = *r.datasets.front();
  QVERIFY2(findWarning(ds, "truncated"), warningCodes(ds).c_str());
  QVERIFY(findWarning(ds, "truncated")->message.find("p1.dcm") != std::string::npos);
  QCOMPARE(ds.image->valueAt(7, 2, 1), 7 + 20 + 100.0);  // rows present are kept
  QCOMPARE(ds.image->valueAt(7, 5, 1), 0.0);             // the rest is the minimum
  QVERIFY(sliceHolds(ds, 2, 2));
}

void TestDicom::truncatedFile() {
  const std::string d = dir("cut");
  SynthImage img;
  img.rows = img.columns = 64;
  const std::string full = d + "/full.dcm";
  QVERIFY(test::writeImage(img, full));
  std::ifstream in(full, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = d + "/cut.dcm";
  std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() - 64 * 2 * 20));
  const LoadResult r = readDicom(cut, {});
  QVERIFY2(r.ok(), describe(r).c_str());
  const Dataset& ds = *r.datasets.front();
  QVERIFY2(findWarning(ds, "truncated"), warningCodes(ds).c_str());
  QCOMPARE(ds.image->valueAt(5, 40, 0), 5 + 400.0);
}

void TestDicom::dicomDir() {
  const std::string d = dir("media");
  QDir().mkpath(QString::fromStdString(d + "/SER1"));
  SynthImage img;
  std::vector<std::string> files;
  for (int k = 0; k < 4; ++k) {
    img.position = {0, 0, 3.0 * (3 - k)};  // written in reverse position order
    img.instanceNumber = k + 1;
    img.value = [k](int i, int j, int) { return i + 10 * j + 100 * (3 - k); };
    const std::string rel = "SER1/IMG000" + std::to_string(k + 1);
    QVERIFY(test::writeImage(img, d + "/" + rel));
    files.push_back(rel);
  }
  std::string error;
  QVERIFY2(test::writeDicomDir(d, files, &error), error.c_str());
  QVERIFY(looksLikeDicom(d + "/DICOMDIR"));
  for (const std::string& path : {d + "/DICOMDIR", d}) {
    const LoadResult r = readDicom(path, {});
    QVERIFY2(r.ok() && r.datasets.size() == 1, describe(r).c_str());
    QVERIFY2(r.rejected.empty(), describe(r).c_str());
    QCOMPARE(r.datasets.front()->geometry().dims[2], 4);
    for (int k = 0; k < 4; ++k) QVERIFY(sliceHolds(*r.datasets.front(), k, k));
  }
}

void TestDicom::enhancedMultiframeMr() {
  const std::string d = dir("enhanced");
  SynthImage img;
  const std::vector<int> zIndex{4, 0, 2, 1, 3};  // frame f lies at position zIndex[f]
  std::vector<std::array<double, 3>> positions;
  for (int z : zIndex) positions.push_back({-5.0, -6.0, 20 + 1.5 * z});
  img.value = [zIndex](int i, int j, int f) { return i + 10 * j + 100 * zIndex[static_cast<std::size_t>(f)]; };
  std::string error;
  QVERIFY2(test::writeEnhancedMr(img, positions, d + "/enhanced.dcm", &error), error.c_str());
  const LoadResult r = readDicom(d + "/enhanced.dcm", {});
  QVERIFY2(r.ok() && r.datasets.size() == 1, describe(r).c_str());
  const Dataset& ds = *r.datasets.front();
  QCOMPARE(ds.geometry().dims, (Index3{8, 6, 5}));
  QVERIFY(std::abs(ds.geometry().spacing[2] - 1.5) < 1e-9);
  QCOMPARE(ds.geometry().origin, (Vec3{-5.0, -6.0, 20.0}));
  for (int k = 0; k < 5; ++k) QVERIFY2(sliceHolds(ds, k, k), std::to_string(k).c_str());
  QVERIFY2(ds.warnings.empty(), warningCodes(ds).c_str());
  QCOMPARE(ds.modality, std::string("MR"));
}

void TestDicom::irregularBeyondToleranceSplits() {
  const std::string d = dir("irregular");
  writeSeries(d, {}, {{0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, 3}, {0, 0, 5.5}, {0, 0, 8}, {0, 0, 10.5}, {0, 0, 13}});
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok() && r.datasets.size() == 2, describe(r).c_str());
  QCOMPARE(r.datasets[0]->geometry().dims[2], 4);
  QCOMPARE(r.datasets[1]->geometry().dims[2], 4);
  QVERIFY(std::abs(r.datasets[1]->geometry().spacing[2] - 2.5) < 1e-9);
  for (const auto& ds : r.datasets) QVERIFY2(findWarning(*ds, "irregular-spacing"), warningCodes(*ds).c_str());
}

void TestDicom::seriesOption() {
  const std::string d = dir("pick");
  SynthImage a, b;
  b.seriesUid = a.seriesUid + ".5";
  writeSeries(d, a, axialStack(2, 1.0), EXS_LittleEndianExplicit, "a");
  writeSeries(d, b, axialStack(3, 1.0), EXS_LittleEndianExplicit, "b");
  LoadOptions o;
  o.seriesUid = b.seriesUid;
  const LoadResult r = readDicom(d, o);
  QVERIFY2(r.ok() && r.datasets.size() == 1, describe(r).c_str());
  QCOMPARE(r.datasets.front()->id, b.seriesUid);
  o.seriesUid = "1.2.3.4.5.6";
  const LoadResult bad = readDicom(d, o);
  QVERIFY(!bad.ok());
  QVERIFY2(bad.error.find(a.seriesUid) != std::string::npos && bad.error.find(b.seriesUid) != std::string::npos,
           bad.error.c_str());
}

void TestDicom::monochrome1Noted() {
  const std::string d = dir("mono1");
  SynthImage img;
  img.photometric = "MONOCHROME1";
  writeSeries(d, img, axialStack(1, 1.0));
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok(), describe(r).c_str());
  QVERIFY2(findWarning(*r.datasets.front(), "monochrome1"), warningCodes(*r.datasets.front()).c_str());
  QVERIFY(sliceHolds(*r.datasets.front(), 0, 0));  // values kept as stored
}

void TestDicom::noPatientDataInDataset() {
  const std::string d = dir("privacy");
  SynthImage img;
  img.seriesDescription = "";
  writeSeries(d, img, axialStack(2, 1.0));
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok(), describe(r).c_str());
  const Dataset& ds = *r.datasets.front();
  QCOMPARE(ds.name, std::string("CT series 3"));
  std::string all = ds.id + ds.name + ds.description;
  for (const Warning& w : ds.warnings) all += w.message;
  QVERIFY2(all.find("Doe") == std::string::npos && all.find("PID-4711") == std::string::npos, all.c_str());
}

void TestDicom::garbageNeverCrashes() {
  const std::string d = dir("garbage");
  std::mt19937 rng(1234);
  auto randomBytes = [&](std::size_t n) {
    std::string s(n, '\0');
    for (char& c : s) c = static_cast<char>(rng() & 0xFF);
    return s;
  };
  std::ofstream(d + "/noise.dcm", std::ios::binary) << randomBytes(4096);
  std::string fake = randomBytes(4096);
  fake.replace(128, 4, "DICM");
  std::ofstream(d + "/fake.dcm", std::ios::binary) << fake;
  std::ofstream(d + "/notes.txt") << "not an image\n";
  for (const char* f : {"/noise.dcm", "/fake.dcm", "/notes.txt"}) {
    const LoadResult r = readDicom(d + f, {});
    QVERIFY(!r.ok());
    QVERIFY2(r.error.find(f + 1) != std::string::npos, r.error.c_str());  // names the file
  }
  SynthImage img;
  writeSeries(d, img, axialStack(3, 1.0));
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok() && r.datasets.size() == 1, describe(r).c_str());
  QVERIFY(findRejected(r, "noise.dcm") && findRejected(r, "fake.dcm") && !findRejected(r, "notes.txt"));

  // Corrupted and cut copies of a valid file: any answer but a crash.
  std::ifstream in(d + "/img1.dcm", std::ios::binary);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string fuzz = dir("fuzz") + "/f.dcm";
  for (int round = 0; round < 300; ++round) {
    std::string bytes = good;
    if (round % 3 == 0) bytes.resize(1 + rng() % (bytes.size() - 1));
    for (int flips = 1 + static_cast<int>(rng() % 12); flips > 0; --flips)
      bytes[rng() % bytes.size()] = static_cast<char>(rng() & 0xFF);
    std::ofstream(fuzz, std::ios::binary | std::ios::trunc) << bytes;
    const LoadResult x = readDicom(fuzz, {});
    QVERIFY(x.ok() || !x.error.empty());
  }
}
