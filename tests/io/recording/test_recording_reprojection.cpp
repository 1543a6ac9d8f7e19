// FIVRS v3 ground truth as a FIVRS reader uses it: the recording cameras (vtk_ext) render a scene
// of known geometry from an oblique head camera, the real SessionRecorder writes the frame and the
// camera pose, and from the file alone (HDF5: /metadata_v3 camera_intrinsic and camera_extrinsic,
// high_frequency_poses/camera_pose, /vision_data depth and segm) every surface pixel's depth is
// reprojected, p_cv = depth * inverse(K) [u + 0.5, v + 0.5, 1], taken to the camera frame through
// the extrinsic and to the anatomy through the pose. The segment the scene has just behind that
// point must be the one whose colour the segmentation image shows there, and the point must lie
// on the segment's surface. (The README's conventions, checked end to end.)
#include <QTemporaryDir>
#include <QtTest>

#include <vtkCamera.h>
#include <vtkNew.h>

#include <array>
#include <cmath>
#include <thread>

#include "io/recording/Hdf5Util.h"
#include "io/recording/SessionRecorder.h"
#include "support/RenderTestScene.h"
#include "vtk_ext/OffscreenRenderer.h"
#include "vtk_ext/RecordingCameras.h"

using namespace fivrs;

namespace {

using Mat3 = std::array<double, 9>;  // row-major

// Rotation matrix (columns x, y, z of the camera frame) -> quaternion (x, y, z, w).
sim::Quat quaternionOf(const Mat3& m) {
  const double tr = m[0] + m[4] + m[8];
  if (tr > 0) {
    const double s = 2 * std::sqrt(tr + 1);
    return {(m[7] - m[5]) / s, (m[2] - m[6]) / s, (m[3] - m[1]) / s, 0.25 * s};
  }
  if (m[0] > m[4] && m[0] > m[8]) {
    const double s = 2 * std::sqrt(1 + m[0] - m[4] - m[8]);
    return {0.25 * s, (m[1] + m[3]) / s, (m[2] + m[6]) / s, (m[7] - m[5]) / s};
  }
  if (m[4] > m[8]) {
    const double s = 2 * std::sqrt(1 + m[4] - m[0] - m[8]);
    return {(m[1] + m[3]) / s, 0.25 * s, (m[5] + m[7]) / s, (m[2] - m[6]) / s};
  }
  const double s = 2 * std::sqrt(1 + m[8] - m[0] - m[4]);
  return {(m[2] + m[6]) / s, (m[5] + m[7]) / s, 0.25 * s, (m[3] - m[1]) / s};
}

// As a FIVRS reader turns the recorded [qx, qy, qz, qw] into a rotation.
Mat3 matrixOf(double x, double y, double z, double w) {
  return {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
          2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
          2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
}

// The head camera's pose as the session records it: x right, y up, z backward.
sim::Pose poseOf(vtkCamera* c) {
  double d[3], up[3];
  c->GetDirectionOfProjection(d);
  c->GetViewUp(up);
  const Vec3 z{-d[0], -d[1], -d[2]};
  Vec3 x{up[1] * z[2] - up[2] * z[1], up[2] * z[0] - up[0] * z[2], up[0] * z[1] - up[1] * z[0]};
  const double n = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  for (double& v : x) v /= n;
  const Vec3 y{z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]};
  sim::Pose p;
  p.position = {c->GetPosition()[0], c->GetPosition()[1], c->GetPosition()[2]};
  p.rotation = quaternionOf({x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]});
  return p;
}

std::vector<double> readDoubles(const H5::H5File& f, const std::string& path) {
  H5::DataSet d = f.openDataSet(path);
  std::vector<double> v(static_cast<std::size_t>(d.getSpace().getSimpleExtentNpoints()));
  d.read(v.data(), H5::PredType::NATIVE_DOUBLE);
  return v;
}

}  // namespace

class TestRecordingReprojection : public QObject {
  Q_OBJECT
 private slots:
  void depthReprojectsOntoTheSegmentation() {
    std::string why;
    if (!OffscreenRenderer::displayAvailable(&why)) QFAIL(why.c_str());
    const auto scene = test::makeRenderScene(128, false);
    RecordingCameraOptions o;
    o.width = 200;
    o.height = 150;
    RecordingCameras cams(o);
    cams.setDataset(scene);
    vtkNew<vtkCamera> head;  // oblique: from anterior, right and above, rolled by the view-up
    head->SetPosition(70, -170, 45);
    head->SetFocalPoint(0, 5, 0);
    head->SetViewUp(0.2, 0, 1);
    head->SetViewAngle(34);
    head->SetClippingRange(50, 400);
    const CameraFrame frame = cams.capture(head, 0.5);

    QTemporaryDir dir;
    recording::RecorderOptions ro;
    ro.folder = dir.path().toStdString();
    ro.cameraWidth = o.width;
    ro.cameraHeight = o.height;
    ro.cameraCompression = recording::CameraCompression::Deflate;  // any HDF5 reader opens it
    ro.camera.verticalViewAngleDeg = head->GetViewAngle();
    ro.camera.stereoBaselineMm = o.baselineMm;
    sim::ChannelOptions channelOptions;
    channelOptions.occupancy = false;
    sim::SimulationChannel channel(channelOptions);
    recording::SessionRecorder recorder(ro, recording::RecordingMetadata::fromDataset(*scene, std::string(64, 'b')),
                                        channel);
    QVERIFY2(recorder.start(), recorder.lastError().c_str());
    QVERIFY(recorder.cameraInput().pushPose(0.5, poseOf(head)));
    QVERIFY(recorder.cameraInput().push(frame));
    recorder.stop();
    QVERIFY2(recorder.ok(), recorder.lastError().c_str());
    QCOMPARE(recorder.stats().cameraFrames, uint64_t(1));

    // From here on only the file.
    recording::QuietHdf5Errors quiet;
    const H5::H5File f(recorder.files().front(), H5F_ACC_RDONLY);
    const std::vector<double> k = readDoubles(f, "/metadata_v3/camera_intrinsic");
    const std::vector<double> e = readDoubles(f, "/metadata_v3/camera_extrinsic");
    const std::vector<double> pose = readDoubles(f, "/physics_data/continuous_data/high_frequency_poses/camera_pose/pose");
    QCOMPARE(pose.size(), std::size_t(7));
    H5::DataSet depthSet = f.openDataSet("/vision_data/continuous_data/depth");
    hsize_t dims[3];
    depthSet.getSpace().getSimpleExtentDims(dims);
    QCOMPARE(dims[0], hsize_t(1));
    const int h = int(dims[1]), w = int(dims[2]);
    std::vector<float> depth(std::size_t(w) * h);
    depthSet.read(depth.data(), H5::PredType::NATIVE_FLOAT);
    std::vector<uint8_t> segm(std::size_t(w) * h * 3);
    f.openDataSet("/vision_data/continuous_data/segm").read(segm.data(), H5::PredType::NATIVE_UINT8);

    const Mat3 r = matrixOf(pose[3], pose[4], pose[5], pose[6]);
    const auto& segments = scene->segmentation->segments();
    int surface = 0, agree = 0, onSurface = 0;
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const float d = depth[std::size_t(v) * w + u];
        if (d <= 0) continue;
        ++surface;
        // OpenCV camera frame, then ours (inverse of the extrinsic: its 3x3 is its own
        // transpose), then the anatomy.
        const double cv[3] = {d * (u + 0.5 - k[2]) / k[0], d * (v + 0.5 - k[5]) / k[4], double(d)};
        double cam[3];
        for (int a = 0; a < 3; ++a) cam[a] = e[0 * 4 + a] * cv[0] + e[1 * 4 + a] * cv[1] + e[2 * 4 + a] * cv[2];
        Vec3 p, ray;
        for (int a = 0; a < 3; ++a) {
          p[a] = pose[std::size_t(a)] + r[a * 3 + 0] * cam[0] + r[a * 3 + 1] * cam[1] + r[a * 3 + 2] * cam[2];
          ray[a] = p[a] - pose[std::size_t(a)];
        }
        const double len = std::sqrt(ray[0] * ray[0] + ray[1] * ray[1] + ray[2] * ray[2]);
        const auto along = [&](double mm) {
          return Vec3{p[0] + ray[0] / len * mm, p[1] + ray[1] / len * mm, p[2] + ray[2] / len * mm};
        };
        // Just behind the surface point is the segment; just in front of it, air.
        const int label = test::sceneLabelAt(along(0.6));
        if (label > 0 && test::sceneLabelAt(along(-1.5)) == 0) ++onSurface;
        if (label <= 0) continue;
        const Color c = segments[std::size_t(label - 1)].color;
        const uint8_t* px = &segm[(std::size_t(v) * w + u) * 3];
        if (std::abs(px[0] - std::lround(c.r * 255)) <= 1 && std::abs(px[1] - std::lround(c.g * 255)) <= 1 &&
            std::abs(px[2] - std::lround(c.b * 255)) <= 1)
          ++agree;
      }
    QVERIFY2(surface > w * h / 10, qPrintable(QString("%1 surface pixels").arg(surface)));
    // Pixels on the silhouettes of the ball and the rod may fall either side.
    QVERIFY2(agree >= surface * 97 / 100, qPrintable(QString("%1 of %2 pixels agree").arg(agree).arg(surface)));
    QVERIFY2(onSurface >= surface * 95 / 100, qPrintable(QString("%1 of %2 on the surface").arg(onSurface).arg(surface)));
  }
};

QTEST_MAIN(TestRecordingReprojection)
#include "test_recording_reprojection.moc"
