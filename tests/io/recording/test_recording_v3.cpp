// The FIVRS v3 fields of every batch file (INTERFACES.md "Recording", MetadataV3.h), read back
// with HDF5 itself from files the real SessionRecorder wrote: /metadata_v3 camera_intrinsic from
// the camera's view angle and size, camera_extrinsic, baseline only with a stereo pair,
// voxel_volume with its units, the README; and voxel_color beside voxel_label, row for row, the
// colour of each removed voxel's segment.
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <string>
#include <vector>

#include "RecordingTestUtil.h"
#include "SyntheticSession.h"
#include "io/recording/Hdf5Util.h"
#include "io/recording/MetadataV3.h"
#include "io/recording/RecordingSchema.h"
#include "io/recording/SessionRecorder.h"

using namespace fivrs;

namespace {

std::vector<double> readDoubles(const H5::H5File& f, const std::string& path, std::vector<hsize_t>* shape = nullptr) {
  H5::DataSet d = f.openDataSet(path);
  H5::DataSpace space = d.getSpace();
  std::vector<hsize_t> dims(static_cast<std::size_t>(space.getSimpleExtentNdims()));
  if (!dims.empty()) space.getSimpleExtentDims(dims.data());
  if (shape) *shape = dims;
  std::vector<double> values(static_cast<std::size_t>(space.getSimpleExtentNpoints()));
  d.read(values.data(), H5::PredType::NATIVE_DOUBLE);
  return values;
}

std::string readText(const H5::H5File& f, const std::string& path) {
  H5::DataSet d = f.openDataSet(path);
  std::string text;
  d.read(text, d.getStrType());
  return text;
}

rectest::RecordResult recordWith(const QString& folder, const recording::RecordingCameraModel& camera, int width,
                                   int height) {
  rectest::SyntheticOptions o;
  o.seconds = 3.0;
  const rectest::SyntheticSession session = rectest::SyntheticSession::make(o);
  recording::RecorderOptions options;
  options.folder = folder.toStdString();
  options.batchSeconds = 2.0;
  options.camera = camera;
  options.cameraWidth = width;
  options.cameraHeight = height;
  return rectest::recordSession(session, options);
}

}  // namespace

class TestRecordingV3 : public QObject {
  Q_OBJECT
 private slots:
  void intrinsicIsFivrsPinhole() {
    recording::RecordingCameraModel c;
    c.width = 640;
    c.height = 480;
    c.verticalViewAngleDeg = 90.0;  // tan(45 deg) = 1: f = H / 2
    const auto k = recording::cameraIntrinsic(c);
    QCOMPARE(k[0], 240.0);
    QCOMPARE(k[4], 240.0);
    QCOMPARE(k[2], 320.0);
    QCOMPARE(k[5], 240.0);
    QCOMPARE(k[8], 1.0);
    QCOMPARE(k[1] + k[3] + k[6] + k[7], 0.0);
  }

  void stereoRecordingHasEveryField() {
    QTemporaryDir dir;
    recording::RecordingCameraModel camera;
    camera.verticalViewAngleDeg = 40.0;
    camera.stereoBaselineMm = 24.0;
    const auto r = recordWith(dir.path(), camera, 320, 240);
    QVERIFY2(r.started && r.error.empty(), r.error.c_str());
    QCOMPARE(r.files.size(), std::size_t(2));  // every batch file carries the fields
    const recording::RecordingMetadata meta = rectest::SyntheticSession::metadata();
    std::size_t removals = 0;
    for (const std::string& path : r.files) {
      recording::QuietHdf5Errors quiet;
      const H5::H5File f(path, H5F_ACC_RDONLY);
      std::vector<hsize_t> shape;
      const std::vector<double> k = readDoubles(f, "/metadata_v3/camera_intrinsic", &shape);
      QCOMPARE(shape, (std::vector<hsize_t>{3, 3}));
      const double focal = 240.0 / (2.0 * std::tan(20.0 * M_PI / 180.0));
      QVERIFY(std::abs(k[0] - focal) < 1e-9 && std::abs(k[4] - focal) < 1e-9);
      QCOMPARE(k[2], 160.0);
      QCOMPARE(k[5], 120.0);
      const std::vector<double> e = readDoubles(f, "/metadata_v3/camera_extrinsic", &shape);
      QCOMPARE(shape, (std::vector<hsize_t>{4, 4}));
      QCOMPARE(e, (std::vector<double>{1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1}));
      QCOMPARE(readDoubles(f, "/metadata_v3/baseline", &shape), std::vector<double>{24.0});
      QVERIFY(shape.empty());  // a scalar, as FIVRS writes it
      const std::vector<double> volume = readDoubles(f, "/metadata_v3/voxel_volume");
      QVERIFY(std::abs(volume.at(0) - 0.001) < 1e-12);  // 0.1 mm spacing
      H5::DataSet vd = f.openDataSet("/metadata_v3/voxel_volume");
      H5::Attribute units = vd.openAttribute("units");
      std::string unitText;
      units.read(units.getStrType(), unitText);
      QCOMPARE(unitText, std::string("mm^3"));
      const std::string readme = readText(f, "/metadata_v3/README");
      QVERIFY(readme.find("millimetres") != std::string::npos);
      QVERIFY(readme.find("qx, qy, qz, qw") != std::string::npos);
      QVERIFY(readme.find("baseline") != std::string::npos);
      QVERIFY(readme.find("No camera images") == std::string::npos);

      // voxel_color: (K,4) uint8, K as voxel_label, each the colour of its segment.
      H5::DataSet colourSet = f.openDataSet("/physics_data/intermittent_data/voxels_removed/voxel_color");
      QCOMPARE(colourSet.getDataType().getSize(), std::size_t(1));
      hsize_t dims[2] = {0, 0};
      QCOMPARE(colourSet.getSpace().getSimpleExtentNdims(), 2);
      colourSet.getSpace().getSimpleExtentDims(dims);
      QCOMPARE(dims[1], hsize_t(4));
      H5::DataSet labelSet = f.openDataSet("/physics_data/intermittent_data/voxels_removed/voxel_label");
      hsize_t labels = 0;
      labelSet.getSpace().getSimpleExtentDims(&labels);
      QCOMPARE(dims[0], labels);
      std::vector<uint8_t> rgba(dims[0] * 4);
      std::vector<int32_t> label(labels);
      if (labels > 0) {
        colourSet.read(rgba.data(), H5::PredType::NATIVE_UINT8);
        labelSet.read(label.data(), H5::PredType::NATIVE_INT32);
      }
      for (std::size_t n = 0; n < label.size(); ++n) {
        const int s = meta.findSegment(0, label[n]);
        QVERIFY(s >= 0);
        const Color c = meta.segments[std::size_t(s)].colour;
        const uint8_t want[4] = {uint8_t(std::lround(c.r * 255)), uint8_t(std::lround(c.g * 255)),
                                 uint8_t(std::lround(c.b * 255)), 255};
        for (int ch = 0; ch < 4; ++ch) QCOMPARE(rgba[n * 4 + std::size_t(ch)], want[ch]);
      }
      removals += labels;
    }
    QCOMPARE(removals, std::size_t(r.stats.removals));
    QVERIFY(removals > 0);
  }

  void headlessRecordingSaysSoAndHasNoBaseline() {
    QTemporaryDir dir;
    const auto r = recordWith(dir.path(), recording::RecordingCameraModel{}, 0, 0);
    QVERIFY2(r.started && r.error.empty(), r.error.c_str());
    recording::QuietHdf5Errors quiet;
    const H5::H5File f(r.files.front(), H5F_ACC_RDONLY);
    QVERIFY(!recording::pathExists(f, "/metadata_v3/baseline"));
    const std::vector<double> k = readDoubles(f, "/metadata_v3/camera_intrinsic");
    QVERIFY(std::abs(k[4] - 480.0 / (2.0 * std::tan(15.0 * M_PI / 180.0))) < 1e-9);  // 640x480, 30 deg
    QVERIFY(readText(f, "/metadata_v3/README").find("No camera images") != std::string::npos);
    QVERIFY(recording::pathExists(f, "/metadata/segments"));  // our own metadata stays
  }
};

QTEST_GUILESS_MAIN(TestRecordingV3)
#include "test_recording_v3.moc"
