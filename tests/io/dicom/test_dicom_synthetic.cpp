// The DICOM reader on synthetic series written here with DCMTK, geometry and grouping: file
// order, gaps, tilt, several series or orientations in one folder, duplicates, echoes, spacing
// that changes, the series option and what a Dataset may say about the patient.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include "SynthSeries.h"
#include "io/dicom/DicomReader.h"
#include "test_dicom.h"

using namespace fivrs;
using namespace fivrs::test;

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

