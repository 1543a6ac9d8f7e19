// The DICOM reader on synthetic files written here with DCMTK, encodings and content: byte
// orders, deflate, bare data sets, rescale, objects without pixels, truncation, DICOMDIR,
// enhanced multi-frame, MONOCHROME1 and garbage.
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

void TestDicom::rescaleBeyondInt16GivesFloat() {
  // Whole-number rescale, but one value lands outside int16: float32, values exact.
  const std::string d = dir("wide");
  SynthImage img;
  img.writeRescale = true;
  img.intercept = 1000;
  img.value = [](int i, int j, int) { return i == 7 && j == 5 ? 32000 : i + 10 * j; };
  QVERIFY(test::writeImage(img, d + "/wide.dcm"));
  const LoadResult r = readDicom(d, {});
  QVERIFY2(r.ok(), describe(r).c_str());
  const Dataset& ds = *r.datasets.front();
  QCOMPARE(ds.image->scalarType(), ScalarType::Float32);
  QCOMPARE(ds.image->valueAt(7, 5, 0), 33000.0);
  QCOMPARE(ds.image->valueAt(1, 2, 0), 1021.0);
  QCOMPARE(ds.warnings.size(), std::size_t(1));  // `rescaled`, once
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

void TestDicom::hugeHeaderRefused() {
  // A header that claims 65535 x 65535 x 4000 16-bit samples (32 TB) with 100 samples behind it:
  // the header pass refuses it (not even one frame is there), naming the file.
  const std::string d = dir("huge");
  SynthImage img;
  img.rows = img.columns = 65535;
  img.frames = 4000;
  img.pixelCount = 100;
  QVERIFY(test::writeImage(img, d + "/huge.dcm"));
  const LoadResult r = readDicom(d + "/huge.dcm", {});
  QVERIFY2(!r.ok(), describe(r).c_str());
  QVERIFY2(r.error.find("huge.dcm") != std::string::npos && r.error.find("NumberOfFrames is 4000") != std::string::npos,
           describe(r).c_str());
  // 64 single-frame files of that size (550 GB as a volume, 100 samples each): refused by the
  // memory guard before anything is allocated.
  img.frames = 1;
  writeSeries(d, img, axialStack(64, 1.0), EXS_LittleEndianExplicit, "slice");
  QFile::remove(QString::fromStdString(d + "/huge.dcm"));
  const LoadResult series = readDicom(d, {});
  QVERIFY2(!series.ok(), describe(series).c_str());
  QVERIFY2(findRejected(series, "needs"), describe(series).c_str());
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
