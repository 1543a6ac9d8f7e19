// The session's recording cameras on a synthetic scene of known geometry: the segmentation image
// carries each segment's exact colour, the depth image the distance along the view axis in mm,
// and the stereo pair two different views.
#include <QtTest>
#include <cmath>

#include <vtkCamera.h>
#include <vtkNew.h>

#include "vtk_ext/OffscreenRenderer.h"
#include "vtk_ext/RecordingCameras.h"
#include "support/RenderTestScene.h"
#include <cstring>
#include <set>

using namespace fivrs;

namespace {
constexpr double kPi = 3.14159265358979323846;

// The head camera: 200 mm anterior of the origin, looking posterior (+y), superior up.
void placeHead(vtkCamera* c) {
  c->SetPosition(0, -200, 0);
  c->SetFocalPoint(0, 0, 0);
  c->SetViewUp(0, 0, 1);
  c->SetViewAngle(30);
  c->SetClippingRange(50, 400);
}

// Pixel (column, row from the top) where an LPS point lands in that camera.
QPoint pixelOf(double x, double y, double z, int w, int h) {
  const double depth = y + 200.0;
  const double t = std::tan(15.0 * kPi / 180.0);
  const double ndcX = x / depth / (t * double(w) / h), ndcY = z / depth / t;
  return {int(std::lround((ndcX + 1) / 2 * w - 0.5)), int(std::lround((1 - ndcY) / 2 * h - 0.5))};
}

std::array<int, 3> rgbAt(const std::vector<uint8_t>& img, int w, QPoint p) {
  const std::size_t o = (std::size_t(p.y()) * w + p.x()) * 3;
  return {img[o], img[o + 1], img[o + 2]};
}

std::array<int, 3> bytesOf(const Color& c) {
  return {int(std::lround(c.r * 255)), int(std::lround(c.g * 255)), int(std::lround(c.b * 255))};
}
}  // namespace

class TestRecordingCameras : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    std::string why;
    if (!OffscreenRenderer::displayAvailable(&why)) QFAIL(why.c_str());
  }

  void segmentationAndDepthMatchTheScene() {
    const auto scene = test::makeRenderScene(128);
    RecordingCameraOptions o;
    o.width = 320;
    o.height = 240;
    RecordingCameras cams(o);
    cams.setDataset(scene);
    vtkNew<vtkCamera> head;
    placeHead(head);
    const CameraFrame img = cams.capture(head, 1.25);
    QCOMPARE(img.time, 1.25);
    QCOMPARE(int(img.segmentation.size()), 320 * 240 * 3);
    QCOMPARE(int(img.depthMm.size()), 320 * 240);
    const auto& segs = scene->segmentation->segments();

    // The wall (bone) where nothing is in front of it: its own colour, exactly, at y = 9 mm.
    const QPoint wall = pixelOf(20, 9, -22, o.width, o.height);
    const auto wallRgb = rgbAt(img.segmentation, o.width, wall), bone = bytesOf(segs[0].color);
    for (int c = 0; c < 3; ++c) QVERIFY2(std::abs(wallRgb[c] - bone[c]) <= 1, qPrintable(QString("bone %1 %2 %3").arg(wallRgb[0]).arg(wallRgb[1]).arg(wallRgb[2])));
    QVERIFY2(std::abs(img.depthMm[std::size_t(wall.y()) * o.width + wall.x()] - 209.0) < 0.5,
             qPrintable(QString::number(img.depthMm[std::size_t(wall.y()) * o.width + wall.x()])));

    // The ball's front pole, (-4, -17, 4): depth 183 mm, the ball's colour.
    const QPoint pole = pixelOf(-4, -17, 4, o.width, o.height);
    const auto poleRgb = rgbAt(img.segmentation, o.width, pole), ball = bytesOf(segs[1].color);
    for (int c = 0; c < 3; ++c) QVERIFY(std::abs(poleRgb[c] - ball[c]) <= 1);
    QVERIFY2(std::abs(img.depthMm[std::size_t(pole.y()) * o.width + pole.x()] - 183.0) < 0.5,
             qPrintable(QString::number(img.depthMm[std::size_t(pole.y()) * o.width + pole.x()])));

    // Every pixel is black (no surface: depth 0) or one segment's colour: no shading, no blend.
    std::set<std::array<int, 3>> allowed{{0, 0, 0}};
    for (const Segment& s : segs) allowed.insert(bytesOf(s.color));
    int foreign = 0, surface = 0;
    for (std::size_t p = 0; p < img.depthMm.size(); ++p) {
      std::array<int, 3> c{img.segmentation[3 * p], img.segmentation[3 * p + 1], img.segmentation[3 * p + 2]};
      bool near = false;
      for (const auto& a : allowed) near = near || (std::abs(a[0] - c[0]) <= 1 && std::abs(a[1] - c[1]) <= 1 && std::abs(a[2] - c[2]) <= 1);
      foreign += !near;
      const bool black = c == std::array<int, 3>{0, 0, 0};
      surface += !black;
      QVERIFY(black == (img.depthMm[p] == 0.0f));
    }
    QCOMPARE(foreign, 0);
    QVERIFY(surface > int(img.depthMm.size()) / 8);  // the wall covers about a fifth of the view

    // The stereo pair: two views of the scene, shaded, not identical.
    QCOMPARE(int(img.left.size()), 320 * 240 * 3);
    long diff = 0;
    for (std::size_t p = 0; p < img.left.size(); ++p) diff += std::abs(int(img.left[p]) - int(img.right[p]));
    QVERIFY(diff > long(img.left.size()));
  }

  void carvingShowsInEveryCamera() {
    auto scene = test::makeRenderScene(64);
    RecordingCameraOptions o;
    o.width = 160;
    o.height = 120;
    o.stereo = false;
    RecordingCameras cams(o);
    cams.setDataset(scene);
    vtkNew<vtkCamera> head;
    placeHead(head);
    const CameraFrame before = cams.capture(head, 0);
    QVERIFY(before.left.empty());
    // Remove the ball's labels: the wall shows behind it, deeper.
    const ImageGeometry& g = scene->geometry();
    uint8_t* lab = scene->segmentation->layer(0).data<uint8_t>();
    for (std::size_t v = 0; v < g.voxelCount(); ++v) if (lab[v] == 2) lab[v] = 0;
    cams.updateVoxels(g.wholeBox());
    const CameraFrame after = cams.capture(head, 0);
    const QPoint pole = pixelOf(-4, -17, 4, o.width, o.height);
    const std::size_t p = std::size_t(pole.y()) * o.width + pole.x();
    QVERIFY(std::abs(before.depthMm[p] - 183.0) < 1.0);
    QVERIFY2(std::abs(after.depthMm[p] - 209.0) < 1.0, qPrintable(QString::number(after.depthMm[p])));
  }

  // The drill in every image where it is in front of the anatomy: shaded in the stereo pair, the
  // drill's grey in the segmentation image, its distance in the depth image; behind the wall it
  // changes neither.
  void drillShowsWhereItIsInFront() {
    RecordingCameraOptions o;
    o.width = 320;
    o.height = 240;
    RecordingCameras cams(o);
    cams.setDataset(test::makeRenderScene(64));
    vtkNew<vtkCamera> head;
    placeHead(head);
    const CameraFrame bare = cams.capture(head, 0);
    // A 6 mm burr 140 mm from the camera (its front 137 mm), the shaft to the patient's left.
    cams.setDrill({15, -60, -10}, {1, 0, 0}, 6.0, false, true, false);
    const CameraFrame front = cams.capture(head, 0);
    const QPoint tip = pixelOf(15, -60, -10, o.width, o.height);
    const std::size_t p = std::size_t(tip.y()) * o.width + tip.x();
    const std::array<int, 3> grey{kDrillSegmentationRgb[0], kDrillSegmentationRgb[1], kDrillSegmentationRgb[2]};
    QCOMPARE(rgbAt(front.segmentation, o.width, tip), grey);
    QVERIFY2(std::abs(front.depthMm[p] - 137.0) < 0.3, qPrintable(QString::number(front.depthMm[p])));
    QVERIFY(std::abs(bare.depthMm[p] - 209.0) < 0.5);  // the wall without the drill
    // Only the drill's pixels changed, and they hold its grey and a depth in front of the wall.
    int drillPixels = 0;
    for (std::size_t q = 0; q < front.depthMm.size(); ++q) {
      const bool same = std::memcmp(&front.segmentation[3 * q], &bare.segmentation[3 * q], 3) == 0;
      if (same) {
        QCOMPARE(front.depthMm[q], bare.depthMm[q]);
        continue;
      }
      ++drillPixels;
      QVERIFY(std::memcmp(&front.segmentation[3 * q], kDrillSegmentationRgb, 3) == 0);
      QVERIFY(front.depthMm[q] > 130.0f && front.depthMm[q] < 145.0f);
    }
    // The burr's disc (radius ~ 6.4 px at 140 mm) and the shaft: tens to a few hundred pixels.
    QVERIFY2(drillPixels > 100 && drillPixels < 2000, qPrintable(QString::number(drillPixels)));
    long stereoChange = 0;
    for (std::size_t q = 0; q < front.left.size(); ++q) stereoChange += front.left[q] != bare.left[q];
    QVERIFY2(stereoChange > 3 * 100, qPrintable(QString::number(stereoChange)));

    // Behind the wall (its front face is 209 mm away): hidden in the segmentation and depth images.
    cams.setDrill({0, 40, -10}, {0, 1, 0}, 6.0, false, true, false);  // the handpiece further back
    const CameraFrame behind = cams.capture(head, 0);
    QVERIFY(behind.segmentation == bare.segmentation);
    QVERIFY(behind.depthMm == bare.depthMm);
    cams.hideDrill();
    const CameraFrame hidden = cams.capture(head, 0);
    QVERIFY(hidden.segmentation == bare.segmentation);
  }

  void depthPackingRoundTrips() {
    QCOMPARE(RecordingCameras::decodeDepth(0, 0, 0, 2000), 0.0f);
    QCOMPARE(RecordingCameras::decodeDepth(255, 255, 255, 2000), 2000.0f);
    const double mm = 183.25;
    const double v = std::floor(mm / 2000 * 16777215.0 + 0.5);
    const int r = int(v / 65536), g = int((v - r * 65536) / 256), b = int(v - r * 65536 - g * 256);
    QVERIFY(std::abs(RecordingCameras::decodeDepth(uint8_t(r), uint8_t(g), uint8_t(b), 2000) - mm) < 1e-3);
  }
};

QTEST_GUILESS_MAIN(TestRecordingCameras)
#include "test_recording_cameras.moc"
