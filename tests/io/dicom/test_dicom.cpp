// The DICOM reader on real files (shared/data): the GE MR series (order, geometry, oblique,
// irregular spacing, voxels) and one image per transfer syntax, each checked against DCMTK's own
// whole-file decoding, which is a different code path from the reader's frame-by-frame one.
#include "test_dicom.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>

#include "DicomTestWriter.h"
#include "io/dicom/DicomReader.h"

using namespace fivrs;

namespace {

const std::string kData = FIVRS_SHARED_DATA_DIR;
const std::string kMr = kData + "/dicom-mr-series";
const std::string kSyntaxes = kData + "/dicom-transfer-syntaxes";

struct Header {
  std::array<double, 3> ipp{};
  std::array<double, 6> iop{};
  std::array<double, 2> spacing{};
  double slope = 1, intercept = 0;
};

// IPP/IOP/PixelSpacing read with DCMTK directly, for expectations computed in the test.
Header readHeader(const std::string& path) {
  Header h;
  DcmFileFormat ff;
  if (ff.loadFile(path.c_str()).bad()) return h;
  DcmDataset& ds = *ff.getDataset();
  for (unsigned long i = 0; i < 3; ++i) ds.findAndGetFloat64(DCM_ImagePositionPatient, h.ipp[i], i);
  for (unsigned long i = 0; i < 6; ++i) ds.findAndGetFloat64(DCM_ImageOrientationPatient, h.iop[i], i);
  for (unsigned long i = 0; i < 2; ++i) ds.findAndGetFloat64(DCM_PixelSpacing, h.spacing[i], i);
  // findAndGetFloat64 zeroes its output when the attribute is absent.
  if (ds.findAndGetFloat64(DCM_RescaleSlope, h.slope).bad()) h.slope = 1;
  if (ds.findAndGetFloat64(DCM_RescaleIntercept, h.intercept).bad()) h.intercept = 0;
  return h;
}

// Voxel values of slice k as doubles.
std::vector<double> sliceValues(const Dataset& d, int k) {
  const ImageGeometry& g = d.geometry();
  std::vector<double> v;
  for (int j = 0; j < g.dims[1]; ++j)
    for (int i = 0; i < g.dims[0]; ++i) v.push_back(d.image->valueAt(i, j, k));
  return v;
}

}  // namespace

const Warning* findWarning(const Dataset& d, const std::string& code) {
  for (const Warning& w : d.warnings)
    if (w.code == code) return &w;
  return nullptr;
}

std::string warningCodes(const Dataset& d) {
  std::string s;
  for (const Warning& w : d.warnings) s += (s.empty() ? "" : " ") + w.code;
  return s;
}

std::string describe(const LoadResult& r) {
  std::string s = "error='" + r.error + "' datasets=" + std::to_string(r.datasets.size());
  for (const auto& d : r.datasets) {
    s += " [" + d->id + " " + std::to_string(d->geometry().dims[0]) + "x" +
         std::to_string(d->geometry().dims[1]) + "x" + std::to_string(d->geometry().dims[2]) + " " +
         scalarTypeName(d->image->scalarType()) + " {";
    for (const Warning& w : d->warnings) s += w.code + ": " + w.message + " | ";
    s += "}]";
  }
  for (const auto& x : r.rejected) s += " rejected(" + x.id + ", " + std::to_string(x.files) + ": " + x.reason + ")";
  return s;
}

std::string TestDicom::dir(const char* name) const {
  const QString p = tmp_.filePath(QString::fromUtf8(name));
  QDir().mkpath(p);
  return p.toStdString();
}

void TestDicom::mrSeriesFolder() {
  const LoadResult r = readDicom(kMr, {});
  QVERIFY2(r.ok(), describe(r).c_str());
  QCOMPARE(r.format, std::string("dicom"));
  QCOMPARE(r.datasets.size(), std::size_t(1));
  QVERIFY2(r.rejected.empty(), describe(r).c_str());
  const Dataset& d = *r.datasets.front();
  const ImageGeometry& g = d.geometry();
  QCOMPARE(g.dims, (Index3{256, 256, 20}));
  QCOMPARE(d.image->scalarType(), ScalarType::Int16);
  QCOMPARE(d.id, std::string("0.0.0.0.3.8811.2.20010413115754.12432"));
  QCOMPARE(d.name, std::string("FSE PD AXIAL OBL"));
  QCOMPARE(d.modality, std::string("MR"));

  // Expected geometry from the first and last file's own attributes (read with DCMTK here).
  const Header first = readHeader(kMr + "/brain_001.dcm"), last = readHeader(kMr + "/brain_020.dcm");
  const Vec3 row{first.iop[0], first.iop[1], first.iop[2]}, col{first.iop[3], first.iop[4], first.iop[5]};
  const Vec3 n{row[1] * col[2] - row[2] * col[1], row[2] * col[0] - row[0] * col[2], row[0] * col[1] - row[1] * col[0]};
  const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  auto proj = [&](const std::array<double, 3>& p) { return (p[0] * n[0] + p[1] * n[1] + p[2] * n[2]) / nl; };
  const bool firstIsLow = proj(first.ipp) < proj(last.ipp);
  const auto& originFile = firstIsLow ? first.ipp : last.ipp;
  const double step = std::abs(proj(last.ipp) - proj(first.ipp)) / 19.0;
  for (int a = 0; a < 3; ++a) {
    QVERIFY(std::abs(g.origin[static_cast<std::size_t>(a)] - originFile[static_cast<std::size_t>(a)]) < 1e-4);
    QVERIFY(std::abs(g.direction[static_cast<std::size_t>(a * 3 + 0)] - row[static_cast<std::size_t>(a)]) < 1e-5);
    QVERIFY(std::abs(g.direction[static_cast<std::size_t>(a * 3 + 1)] - col[static_cast<std::size_t>(a)]) < 1e-5);
    QVERIFY(std::abs(g.direction[static_cast<std::size_t>(a * 3 + 2)] - n[static_cast<std::size_t>(a)] / nl) < 1e-5);
  }
  QVERIFY(std::abs(g.spacing[0] - first.spacing[1]) < 1e-9);
  QVERIFY(std::abs(g.spacing[1] - first.spacing[0]) < 1e-9);
  QVERIFY2(std::abs(g.spacing[2] - step) < 1e-6, std::to_string(g.spacing[2]).c_str());
  QVERIFY(std::abs(g.spacing[2] - 7.0005) < 1e-3);  // mean step, not dcm2niix's first step 7.0711

  // Oblique planes (7.7 degrees about the L axis), irregular steps; the stack itself advances
  // along the normal, so no gantry tilt.
  QVERIFY2(findWarning(d, "oblique"), warningCodes(d).c_str());
  QVERIFY2(findWarning(d, "irregular-spacing"), warningCodes(d).c_str());
  QVERIFY2(!findWarning(d, "gantry-tilt"), warningCodes(d).c_str());
  QVERIFY(!findWarning(d, "missing-slices") && !findWarning(d, "duplicate-position") && !findWarning(d, "rescaled"));

  // Voxels: slice k is brain_(k+1) (positions increase with the file number), as stored.
  for (int k : {0, 12, 19}) {
    std::vector<double> expected;
    char name[32];
    std::snprintf(name, sizeof name, "/brain_%03d.dcm", k + 1);
    QVERIFY(test::readAllSamples(kMr + name, &expected));
    QVERIFY2(sliceValues(d, k) == expected, name);
  }
}

void TestDicom::progressIsReportedAndCancels() {
  const std::string folder = std::string(FIVRS_SHARED_DATA_DIR) + "/dicom-mr-series";
  std::vector<double> seen;
  LoadOptions o;
  o.progress = [&](double f, const std::string&) { seen.push_back(f); return true; };
  QVERIFY(readDicom(folder, o).ok());
  QVERIFY(seen.size() >= 20);  // one per header at least
  QVERIFY(std::is_sorted(seen.begin(), seen.end()));
  QVERIFY(seen.back() <= 1.0);
  int calls = 0;
  o.progress = [&](double, const std::string&) { return ++calls < 5; };  // cancel on the 5th
  const LoadResult r = readDicom(folder, o);
  QVERIFY(!r.ok());
  QCOMPARE(r.error, std::string("cancelled"));
  QVERIFY(r.datasets.empty());
}

void TestDicom::mrSeriesSingleFile() {
  const LoadResult r = readDicom(kMr + "/brain_005.dcm", {});
  QVERIFY2(r.ok(), describe(r).c_str());
  QCOMPARE(r.datasets.size(), std::size_t(1));
  const ImageGeometry& g = r.datasets.front()->geometry();
  QCOMPARE(g.dims, (Index3{256, 256, 1}));
  const Header h = readHeader(kMr + "/brain_005.dcm");
  for (std::size_t a = 0; a < 3; ++a) QVERIFY(std::abs(g.origin[a] - h.ipp[a]) < 1e-6);
}

void TestDicom::explicitBigEqualsSeriesSlice() {
  // explicit_big.dcm is brain_013 of the MR series (same SOP instance), stored big endian.
  const LoadResult big = readDicom(kSyntaxes + "/explicit_big.dcm", {});
  const LoadResult series = readDicom(kMr, {});
  QVERIFY2(big.ok() && series.ok(), (describe(big) + describe(series)).c_str());
  QCOMPARE(sliceValues(*big.datasets.front(), 0), sliceValues(*series.datasets.front(), 12));
  QCOMPARE(big.datasets.front()->id, series.datasets.front()->id);
}

void TestDicom::everyTransferSyntaxLoads_data() {
  QTest::addColumn<QString>("file");
  QTest::addColumn<int>("cols");
  QTest::addColumn<int>("rows");
  QTest::addColumn<int>("slices");
  QTest::addColumn<QString>("type");
  QTest::addColumn<QString>("codes");
  QTest::newRow("deflated") << "deflated.dcm" << 512 << 512 << 1 << "uint8" << "no-geometry";
  QTest::newRow("explicit_big") << "explicit_big.dcm" << 256 << 256 << 1 << "int16" << "oblique";
  QTest::newRow("explicit_little") << "explicit_little.dcm" << 256 << 256 << 16 << "uint8" << "no-geometry";
  QTest::newRow("implicit_little") << "implicit_little.dcm" << 256 << 256 << 1 << "int16" << "";
  QTest::newRow("jpeg_2000") << "jpeg_2000.dcm" << 512 << 512 << 1 << "int16" << "rescaled";
  QTest::newRow("jpeg_baseline_8bit") << "jpeg_baseline_8bit.dcm" << 512 << 512 << 96 << "uint8" << "no-geometry";
  QTest::newRow("jpeg_lossless_sel1") << "jpeg_lossless_sel1.dcm" << 512 << 400 << 1 << "int16" << "";
  QTest::newRow("jpeg_ls") << "jpeg_ls.dcm" << 1024 << 1024 << 1 << "float32" << "oblique rescaled";
  QTest::newRow("rle") << "rle.dcm" << 512 << 512 << 1 << "int16" << "rescaled";
}

void TestDicom::everyTransferSyntaxLoads() {
  QFETCH(QString, file);
  QFETCH(int, cols);
  QFETCH(int, rows);
  QFETCH(int, slices);
  QFETCH(QString, type);
  QFETCH(QString, codes);
  const LoadResult r = readDicom(kSyntaxes + "/" + file.toStdString(), {});
  QVERIFY2(r.ok(), describe(r).c_str());
  QCOMPARE(r.datasets.size(), std::size_t(1));
  const Dataset& d = *r.datasets.front();
  QCOMPARE(d.geometry().dims, (Index3{cols, rows, slices}));
  QCOMPARE(QString(scalarTypeName(d.image->scalarType())), type);
  QCOMPARE(QString::fromStdString(warningCodes(d)), codes);
  const auto range = d.image->range();
  QVERIFY2(range.second > range.first, "a decoded image is not constant");
}

void TestDicom::compressedMatchesDcmtkDecoding_data() {
  QTest::addColumn<QString>("file");
  for (const char* f : {"deflated.dcm", "explicit_little.dcm", "implicit_little.dcm", "jpeg_baseline_8bit.dcm",
                        "jpeg_lossless_sel1.dcm", "jpeg_ls.dcm", "rle.dcm"})
    QTest::newRow(f) << f;
}

void TestDicom::compressedMatchesDcmtkDecoding() {
  QFETCH(QString, file);
  const std::string path = kSyntaxes + "/" + file.toStdString();
  std::vector<double> stored;
  std::string why;
  QVERIFY2(test::readAllSamples(path, &stored, &why), why.c_str());
  const Header h = readHeader(path);
  const LoadResult r = readDicom(path, {});
  QVERIFY2(r.ok(), describe(r).c_str());
  const Dataset& d = *r.datasets.front();
  QCOMPARE(d.image->voxelCount(), stored.size());
  for (std::size_t v = 0; v < stored.size(); ++v) {
    const double expected = stored[v] * h.slope + h.intercept;
    if (std::abs(d.image->valueAt(v) - expected) > 1e-4 * std::max(1.0, std::abs(expected)))
      QFAIL(("voxel " + std::to_string(v) + ": " + std::to_string(d.image->valueAt(v)) + " != " +
             std::to_string(expected)).c_str());
  }
}

void TestDicom::jpeg2000MatchesDcm2niix() {
  // DCMTK cannot decode JPEG 2000, so the reference is dcm2niix v1.0.20220720 (its own DICOM
  // parsing and fragment handling around OpenJPEG), values printed from its NIfTI output (raw +
  // scl_inter -1024; it stores rows bottom-up, so its row r is our row 511 - r).
  const LoadResult r = readDicom(kSyntaxes + "/jpeg_2000.dcm", {});
  QVERIFY2(r.ok(), describe(r).c_str());
  const Volume& v = *r.datasets.front()->image;
  QCOMPARE(v.scalarType(), ScalarType::Int16);
  double sum = 0;
  for (std::size_t i = 0; i < v.voxelCount(); ++i) sum += v.valueAt(i);
  QCOMPARE(sum, 40056223.0 - 512.0 * 512.0 * 1024.0);
  QCOMPARE(v.range(), (std::pair<double, double>(-2315 - 1024, 2409 - 1024)));
  QCOMPARE(v.valueAt(0, 511, 0), -1996 - 1024.0);
  QCOMPARE(v.valueAt(100, 311, 0), 196 - 1024.0);
}

void TestDicom::looksLikeDicomOnRealFiles() {
  QVERIFY(looksLikeDicom(kMr));
  QVERIFY(looksLikeDicom(kMr + "/brain_001.dcm"));
  QVERIFY(looksLikeDicom(kSyntaxes + "/jpeg_2000.dcm"));
  QVERIFY(!looksLikeDicom(kData + "/README.md"));
  QVERIFY(!looksLikeDicom(kData + "/nrrd-encodings"));
  QVERIFY(!looksLikeDicom(kData + "/does-not-exist"));
}

void TestDicom::browserScan() {
  std::atomic<bool> cancel{false};
  int calls = 0, lastTotal = 0;
  std::string error;
  const auto list = scanDicomSeries(kMr, &cancel, [&](int, int total) { ++calls, lastTotal = total; }, &error);
  QCOMPARE(lastTotal, 20);
  QVERIFY2(error.empty(), error.c_str());
  QCOMPARE(list.size(), std::size_t(1));
  QCOMPARE(list[0].images, 20);
  QCOMPARE(list[0].modality, std::string("MR"));
  QCOMPARE(list[0].patientId, std::string("123565"));  // the browser may show it; Datasets never
  QCOMPARE(list[0].dims, std::vector<std::string>{"256x256x20"});
  QVERIFY(list[0].loadable);
  QCOMPARE(calls, 20);
}

QTEST_GUILESS_MAIN(TestDicom)
