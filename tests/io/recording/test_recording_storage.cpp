// How rows and frames are stored: rows of an unfinished chunk wait in memory (through up to 2 commits),
// the three 1 kHz groups share one time_stamp dataset, and camera frames compressed outside
// HDF5 (ChunkCompressor: deflate or LZ4, + H5Dwrite_chunk) decode exactly through HDF5's filters
// (the built-in LZ4 filter here, h5py's and the LZ4 plugin in a python child).
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include <H5Cpp.h>

#include <cstring>
#include <random>

#include "RecordingTest.h"
#include "RecordingTestUtil.h"
#include "io/recording/ChunkCodecs.h"
#include "io/recording/Hdf5Util.h"
#include "io/recording/RecordingFile.h"
#include "io/recording/RecordingSchema.h"

using namespace fivrs;
using namespace fivrs::rectest;

namespace {

const std::string kPoses = std::string(recording::kPosesGroup) + "/";

sim::DrillState stateAt(int n) {
  sim::DrillState s;
  s.time = 0.001 * n;
  s.goal.position = {double(n), 0, 0};
  s.burr.position = {0, double(n), 0};
  s.force = {0, 0, double(n)};
  return s;
}

// Rows of `dataset` in the file as another process sees it now (SWMR read of a live file).
hsize_t rowsOnDisk(const std::string& path, const std::string& dataset) {
  recording::QuietHdf5Errors quiet;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, recording::fileAccess(true).getId());
  if (f < 0) return hsize_t(-1);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  hsize_t dims[2] = {0, 0};
  if (d >= 0) {
    const hid_t s = H5Dget_space(d);
    H5Sget_simple_extent_dims(s, dims, nullptr);
    H5Sclose(s);
    H5Dclose(d);
  }
  H5Fclose(f);
  return d >= 0 ? dims[0] : hsize_t(-1);
}

template <typename T>
std::vector<T> readAll(const std::string& path, const std::string& dataset, const H5::PredType& type) {
  H5::H5File f(path, H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, recording::fileAccess(true));
  H5::DataSet d = f.openDataSet(dataset);
  const hssize_t n = d.getSpace().getSimpleExtentNpoints();
  std::vector<T> v(static_cast<std::size_t>(n));
  if (n > 0) d.read(v.data(), type);
  return v;
}

}  // namespace

void TestRecording::partialChunksWaitForTheirHold() {
  QTemporaryDir dir;
  for (int hold : {2, 0}) {
    const std::string path = dir.filePath(QString("hold%1.h5").arg(hold)).toStdString();
    recording::FileOptions o;
    o.storage.continuous.chunkRows = 8;
    o.storage.partialChunkHoldCommits = hold;
    recording::RecordingFile file(path, SyntheticSession::metadata(), 0, o);
    for (int n = 0; n < 20; ++n) file.add(stateAt(n));
    file.commit();
    // Two full chunks are written at once; the 4 rows of the third wait through 2 commits. Every
    // column of a group has as many rows as the others.
    const hsize_t expected = hold > 0 ? 16 : 20;
    for (const std::string& d : {kPoses + "drill_pose/time_stamp", kPoses + "drill_pose/pose", kPoses + "burr_pose/pose",
                                 kPoses + "burr_pose/time_stamp", std::string(recording::kForceGroup) + "/wrench",
                                 std::string(recording::kForceGroup) + "/time_stamp"})
      QVERIFY2(rowsOnDisk(path, d) == expected,
               qPrintable(QString("%1: %2 rows on disk, expected %3").arg(d.c_str()).arg(rowsOnDisk(path, d)).arg(expected)));
    QCOMPARE(file.pendingRows(), std::size_t(20 - expected));
    file.add(stateAt(20));  // same unfinished chunk: its hold goes on
    file.commit();
    QCOMPARE(rowsOnDisk(path, kPoses + "drill_pose/pose"), hold > 0 ? hsize_t(16) : hsize_t(21));
    file.commit();  // held through 2 commits: written at the third
    QCOMPARE(rowsOnDisk(path, kPoses + "drill_pose/pose"), hold > 0 ? hsize_t(21) : hsize_t(21));
    for (int n = 21; n < 24; ++n) file.add(stateAt(n));  // completes the third chunk: written at once
    file.commit();
    QCOMPARE(rowsOnDisk(path, kPoses + "drill_pose/pose"), hsize_t(24));
    for (int n = 24; n < 26; ++n) file.add(stateAt(n));
    file.commit();
    QCOMPARE(rowsOnDisk(path, kPoses + "drill_pose/pose"), hold > 0 ? hsize_t(24) : hsize_t(26));
    file.close();
    QCOMPARE(rowsOnDisk(path, kPoses + "drill_pose/pose"), hsize_t(26));
    // One time_stamp for the three groups: the same values under every name.
    const auto drill = readAll<double>(path, kPoses + "drill_pose/time_stamp", H5::PredType::NATIVE_DOUBLE);
    QCOMPARE(drill.size(), std::size_t(26));
    QCOMPARE(readAll<double>(path, kPoses + "burr_pose/time_stamp", H5::PredType::NATIVE_DOUBLE), drill);
    QCOMPARE(readAll<double>(path, std::string(recording::kForceGroup) + "/time_stamp", H5::PredType::NATIVE_DOUBLE),
             drill);
    const auto wrench = readAll<double>(path, std::string(recording::kForceGroup) + "/wrench", H5::PredType::NATIVE_DOUBLE);
    QCOMPARE(wrench[19 * 6 + 2], 19.0);
  }
}

void TestRecording::cameraChunksDecodeExactly_data() {
  QTest::addColumn<int>("compression");
  QTest::newRow("deflate") << int(recording::CameraCompression::Deflate);
  QTest::newRow("lz4") << int(recording::CameraCompression::Lz4);
  QTest::newRow("none") << int(recording::CameraCompression::None);
}

void TestRecording::cameraChunksDecodeExactly() {
  QFETCH(int, compression);
  const auto codec = recording::CameraCompression(compression);
  QTemporaryDir dir;
  const std::string path = dir.filePath("frames.h5").toStdString();
  const int w = 64, h = 48;
  std::mt19937 random(7);
  std::vector<CameraFrame> frames(3);
  for (std::size_t n = 0; n < frames.size(); ++n) {
    CameraFrame& f = frames[n];
    f.time = 0.1 * double(n);
    f.width = w;
    f.height = h;
    f.left.resize(std::size_t(w) * h * 3);
    for (auto& b : f.left) b = static_cast<uint8_t>(random());  // noise: stored as it is
    f.right.resize(f.left.size());
    for (std::size_t i = 0; i < f.right.size(); ++i) f.right[i] = static_cast<uint8_t>((i / 3) % w + n);
    f.segmentation.assign(f.left.size(), 0);
    std::fill(f.segmentation.begin(), f.segmentation.begin() + 3 * w * 10, uint8_t(200));
    f.depthMm.resize(std::size_t(w) * h);
    for (std::size_t i = 0; i < f.depthMm.size(); ++i) f.depthMm[i] = 150.0f + 0.01f * float(i % w) + float(n);
  }
  {
    recording::FileOptions o;
    o.cameraWidth = w;
    o.cameraHeight = h;
    o.cameraCompression = codec;
    recording::RecordingFile file(path, SyntheticSession::metadata(), 0, o);
    for (const CameraFrame& f : frames) QVERIFY(file.add(f));
    file.close();
  }
  const std::string g = std::string(recording::kVisionGroup) + "/";
  const auto left = readAll<uint8_t>(path, g + "l_img", H5::PredType::NATIVE_UINT8);
  const auto right = readAll<uint8_t>(path, g + "r_img", H5::PredType::NATIVE_UINT8);
  const auto segm = readAll<uint8_t>(path, g + "segm", H5::PredType::NATIVE_UINT8);
  const auto depth = readAll<float>(path, g + "depth", H5::PredType::NATIVE_FLOAT);
  const std::size_t rgb = std::size_t(w) * h * 3, px = std::size_t(w) * h;
  QCOMPARE(left.size(), rgb * frames.size());
  QCOMPARE(depth.size(), px * frames.size());
  QFile expected(dir.filePath("expected.bin"));  // every image's bytes in file order, for h5py
  QVERIFY(expected.open(QIODevice::WriteOnly));
  for (std::size_t n = 0; n < frames.size(); ++n) {
    QVERIFY(std::equal(frames[n].left.begin(), frames[n].left.end(), left.begin() + long(n * rgb)));
    QVERIFY(std::equal(frames[n].right.begin(), frames[n].right.end(), right.begin() + long(n * rgb)));
    QVERIFY(std::equal(frames[n].segmentation.begin(), frames[n].segmentation.end(), segm.begin() + long(n * rgb)));
    QVERIFY(std::memcmp(frames[n].depthMm.data(), depth.data() + n * px, px * sizeof(float)) == 0);
  }
  for (const auto* v : {&left, &right, &segm})
    expected.write(reinterpret_cast<const char*>(v->data()), qint64(v->size()));
  expected.write(reinterpret_cast<const char*>(depth.data()), qint64(depth.size() * sizeof(float)));
  expected.close();
  // The compressible images are stored compressed, the noise as it is (the filters skipped).
  H5::H5File f(path, H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, recording::fileAccess(true));
  const hsize_t segmStored = f.openDataSet(g + "segm").getStorageSize();
  const hsize_t depthStored = f.openDataSet(g + "depth").getStorageSize();
  if (codec == recording::CameraCompression::None) {
    QCOMPARE(segmStored, hsize_t(rgb * frames.size()));
  } else {
    QVERIFY(segmStored < rgb * frames.size() / 10);
    QVERIFY(depthStored < px * sizeof(float) * frames.size() / 2);
  }
  QCOMPARE(f.openDataSet(g + "l_img").getStorageSize(), hsize_t(rgb * frames.size()));
  f.close();

  // Another HDF5 reader decodes them: h5py through its own filters (deflate, HDF5's built-in;
  // LZ4 through Debian's hdf5-filter-plugin, found without configuration).
  if (QProcess::execute("/usr/bin/python3", {"-c", "import h5py"}) != 0) QSKIP("python3-h5py missing");
  QProcess py;
  py.start("/usr/bin/python3", {"-c", QString(R"(
import h5py, numpy as np, sys
with h5py.File(sys.argv[1], "r") as h:
    g = h["%1"]
    got = b"".join(np.ascontiguousarray(g[n][()]).tobytes() for n in ("l_img", "r_img", "segm", "depth"))
    print(sorted(g["segm"]._filters))
sys.exit(0 if got == open(sys.argv[2], "rb").read() else 3)
)").arg(recording::kVisionGroup),
                                QString::fromStdString(path), dir.filePath("expected.bin")});
  QVERIFY(py.waitForFinished(60000));
  const QString out = QString::fromUtf8(py.readAllStandardOutput() + py.readAllStandardError());
  QVERIFY2(py.exitCode() == 0, qPrintable("h5py did not read the frames back exactly: " + out));
  if (codec == recording::CameraCompression::Lz4) QVERIFY2(out.contains("32004"), qPrintable(out));
  if (codec == recording::CameraCompression::Deflate) QVERIFY2(out.contains("gzip"), qPrintable(out));
}

// A damaged LZ4 chunk (a user's broken file) fails that read with an HDF5 error; the process goes
// on and the other chunks still read.
void TestRecording::damagedLz4ChunksFailTheRead() {
  QTemporaryDir dir;
  const std::string path = dir.filePath("damaged.h5").toStdString();
  const hsize_t n = 4096;
  std::vector<uint8_t> good(n);
  for (hsize_t i = 0; i < n; ++i) good[i] = static_cast<uint8_t>(i / 64);
  recording::ChunkLz4 codec;
  const recording::ChunkCompressor::Chunk packed = codec.compress(good.data(), n, 1);
  QCOMPARE(packed.filterMask, 0u);
  const std::vector<uint8_t> valid(static_cast<const uint8_t*>(packed.data),
                                   static_cast<const uint8_t*>(packed.data) + packed.bytes);
  std::vector<std::vector<uint8_t>> chunks = {valid};
  chunks.push_back({valid.begin(), valid.begin() + 10});  // shorter than the header
  chunks.push_back(valid);
  chunks.back()[3] = 0x7f;  // claims a huge original size
  chunks.push_back(valid);
  chunks.back()[15] ^= 0x01;  // the block's compressed size is off by one
  chunks.push_back(valid);
  for (std::size_t i = 20; i < chunks.back().size(); i += 7) chunks.back()[i] ^= 0x5a;  // garbled LZ4 data
  {
    H5::H5File f(path, H5F_ACC_EXCL, H5::FileCreatPropList::DEFAULT, recording::fileAccess(true));
    const hsize_t dims[1] = {n * chunks.size()}, chunk[1] = {n};
    H5::DSetCreatPropList p;
    p.setChunk(1, chunk);
    codec.declare(p);
    H5::DataSet d = f.createDataSet("d", H5::PredType::NATIVE_UINT8, H5::DataSpace(1, dims), p);
    for (std::size_t c = 0; c < chunks.size(); ++c) {
      const hsize_t offset[1] = {n * c};
      QVERIFY(H5Dwrite_chunk(d.getId(), H5P_DEFAULT, 0, offset, chunks[c].size(), chunks[c].data()) >= 0);
    }
  }
  recording::QuietHdf5Errors quiet;
  H5::H5File f(path, H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, recording::fileAccess(false));
  H5::DataSet d = f.openDataSet("d");
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    std::vector<uint8_t> out(n);
    const hsize_t start[1] = {n * c}, count[1] = {n};
    H5::DataSpace fs = d.getSpace();
    fs.selectHyperslab(H5S_SELECT_SET, count, start);
    bool failed = false;
    try {
      d.read(out.data(), H5::PredType::NATIVE_UINT8, H5::DataSpace(1, count), fs);
    } catch (const H5::Exception&) {
      failed = true;
    }
    if (c == 0) QVERIFY2(!failed && out == good, "the intact chunk reads back");
    else QVERIFY2(failed, qPrintable(QString("damaged chunk %1 was read as if intact").arg(c)));
  }
}
