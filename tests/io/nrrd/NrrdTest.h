#pragma once
// NRRD / seg.nrrd reader and writer tests: the real files in shared/data, synthetic fixtures
// written into a temporary folder, lying headers, and write -> read round trips. The slots are
// implemented across test_nrrd_*.cpp by topic.
#include <QObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cstdint>
#include <string>
#include <vector>

#include "core/Dataset.h"
#include "io/common/LoadResult.h"

class TestNrrd : public QObject {
  Q_OBJECT

 private slots:
  // test_nrrd_real.cpp
  void everyEncodingFileLoadsOrIsRejected();
  void ballVariantsGiveIdenticalVoxels();
  void ctChestGeometry();
  void slicerSegmentation();
  void smallDimensionalFiles();

  // test_nrrd_synthetic.cpp
  void bigEndianInt16();
  void asciiAndHex();
  void rasAndLasConvertedToLps();
  void spacingsOnlyAndNoGeometry();
  void detachedListAndPrintf();
  void layeredSegmentationWithOverlap();
  void emptySegmentation();
  void headerOver4KB();
  void croppedExtent();
  void legacySegmentation();

  // test_nrrd_errors.cpp
  void hugeSizesAreRefused();
  void lyingHeadersGiveErrors_data();
  void lyingHeadersGiveErrors();
  void memoryCapIsEnforced();

  // test_nrrd_gzip.cpp
  void wholeInflateDecodesMembers();
  void gzipPayloadsLoad_data();
  void gzipPayloadsLoad();
  void damagedGzipGivesErrors_data();
  void damagedGzipGivesErrors();

  // test_nrrd_roundtrip.cpp
  void plainRoundTrip();
  void ctRoundTrip();
  void slicerSegmentationRoundTrip();
  void layeredRoundTrip();
  void writtenSegHeaderLooksLikeSlicers();
  void labelmapWithoutSegmentationWritesSegments();
  void writeErrors();

  // test_nrrd_materials.cpp
  void segmentMaterialsRoundTrip();

 private:
  QTemporaryDir tmp_;
};

namespace nrrdtest {

std::string dataDir();  // FIVRS_SHARED_DATA_DIR
// Writes header + payload into the test's temporary folder and returns the path.
std::string writeFixture(const QTemporaryDir& dir, const std::string& name, const std::string& header,
                         const std::vector<std::uint8_t>& payload = {});
std::vector<std::uint8_t> gzip(const std::vector<std::uint8_t>& data);
std::vector<std::uint8_t> readBytes(const std::string& path);
// The one dataset of a successful load (QVERIFY-style failure otherwise).
std::shared_ptr<fivrs::Dataset> only(const fivrs::LoadResult& r);

}  // namespace nrrdtest
