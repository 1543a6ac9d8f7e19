// The HMD distortion pass on real frames (Xvfb + llvmpipe): synthetic flat-coloured scenes whose
// eye-image positions follow from the stereo geometry, pushed through the pass and measured on the
// side-by-side frame against the CPU lens model (LensDistortion) and StereoRig's prediction; and
// the ray-cast volume inside the pass against the plain window.
//
// FIVRS_TEST_ARTIFACTS=<dir> keeps the frames for a human to look at.
#include <QDir>
#include <QImage>
#include <QTest>

#include <cmath>
#include <cstring>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "HmdTestScene.h"
#include "ImageCompare.h"
#include "support/RenderTestScene.h"
#include "vtk_ext/HmdDistortionPass.h"
#include "render/LensDistortion.h"
#include "vtk_ext/OffscreenRenderer.h"
#include "vtk_ext/StereoRig.h"

using namespace fivrs;

namespace {

// Eye images of the Vive Pro's aspect (0.9), small enough for llvmpipe.
constexpr int kEyeW = 630, kEyeH = 700;
constexpr double kDistance = 300.0;  // head to the focal point (the zero-parallax plane)
constexpr double kFov = 60.0;
constexpr double kPi = 3.14159265358979323846;

QImage toQImage(const RgbImage& f) {
  QImage img(f.width, f.height, QImage::Format_RGB888);
  for (int y = 0; y < f.height; ++y)
    std::memcpy(img.scanLine(y), f.rgb.data() + std::size_t(y) * f.width * 3, std::size_t(f.width) * 3);
  return img.convertToFormat(QImage::Format_RGB32);
}

void keep(const QImage& img, const char* name) {
  const QString dir = qEnvironmentVariable("FIVRS_TEST_ARTIFACTS");
  if (!dir.isEmpty()) img.save(QDir(dir).filePath(QString("hmd_%1.png").arg(name)));
}

HeadsetProfile viveProFor(double fov = kFov) {
  HeadsetProfile p;
  HeadsetProfile::preset("vive-pro", &p);
  p.verticalFovDeg = fov;
  return p;
}

HeadsetProfile undistorted(HeadsetProfile p) {
  p.model = DistortionModel::Fivrs;
  p.k1 = p.k2 = p.k3 = 0.0;
  p.scale = 1.0;
  p.chroma[0] = p.chroma[1] = p.chroma[2] = 1.0;
  return p;
}

double halfWindowWidth(double fov = kFov) { return kDistance * std::tan(0.5 * fov * kPi / 180.0) * 0.9; }

// A window showing 2 eye images through the pass.
struct HmdWindow {
  OffscreenRenderer r{2 * kEyeW, kEyeH};
  vtkNew<HmdDistortionPass> pass;
  explicit HmdWindow(const HeadsetProfile& p) {
    pass->setProfile(p);
    r.renderer()->SetPass(pass);
    r.renderer()->SetBackground(0, 0, 0);
    r.renderer()->SetGradientBackground(false);
    test::setHeadCamera(r.renderer(), kDistance);
  }
  ~HmdWindow() { r.renderer()->SetPass(nullptr); }
  QImage grab() { return toQImage(r.grab()); }
};

// Frame pixel of a normalised panel point of an eye (frame rows run top to bottom).
QPointF framePoint(const HmdDistortionPass::Layout& l, int eye, const Vec2& panel, int frameHeight) {
  const double px = l.eyeX[eye] + panel[0] * l.eyeWidth - 0.5;
  const double py = l.eyeY + panel[1] * l.eyeHeight - 0.5;
  return {px, frameHeight - 1 - py};
}

int channel(QRgb c, int ch) { return ch == 0 ? qRed(c) : ch == 1 ? qGreen(c) : qBlue(c); }

// Centre of a dark strip on a white wall along row y, within +-window px of x0: the centroid of
// the missing brightness (255 - value) of one channel.
double darkCentroid(const QImage& img, int y, double x0, int window, int ch) {
  double sum = 0, sumX = 0;
  for (int x = int(std::floor(x0)) - window; x <= int(std::ceil(x0)) + window; ++x) {
    if (x < 0 || x >= img.width()) continue;
    const double w = 255 - channel(img.pixel(x, y), ch);
    sum += w;
    sumX += w * x;
  }
  return sum > 0 ? sumX / sum : -1;
}

// The panel x (0..1) on row v whose sample comes from eye-image x = u in that channel.
double panelXFor(const LensDistortion& lens, int eye, double u, double v, int ch) {
  double lo = lens.lensCenter(eye)[0], hi = 1.0;
  if (u < lens.sourceFor({lo, v}, eye, ch)[0]) lo = 0.0, hi = lens.lensCenter(eye)[0];
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (lens.sourceFor({mid, v}, eye, ch)[0] < u ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Blob {
  int count = 0;
  double x = 0, y = 0;
};

// Pixels of one colour in [x0, x1) of the frame.
template <typename Pred> Blob blob(const QImage& img, int x0, int x1, Pred is) {
  Blob b;
  for (int y = 0; y < img.height(); ++y)
    for (int x = x0; x < x1; ++x)
      if (is(img.pixel(x, y))) ++b.count, b.x += x, b.y += y;
  if (b.count) b.x /= b.count, b.y /= b.count;
  return b;
}

}  // namespace

class TestHmdPass : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    std::string why;
    if (!OffscreenRenderer::displayAvailable(&why)) QFAIL(why.c_str());
  }

  void frameIsTwoEyesWithDarkCorners() {
    HmdWindow w(viveProFor());
    test::addStripedWall(w.r.renderer(), kDistance, halfWindowWidth(), {0.3, 0.7}, 0.01);
    const QImage frame = w.grab();
    keep(frame, "wall");
    QVERIFY2(w.pass->lastError().empty(), w.pass->lastError().c_str());
    QCOMPARE(frame.size(), QSize(2 * kEyeW, kEyeH));
    const auto l = HmdDistortionPass::layout(w.pass->profile(), frame.width(), frame.height());
    QCOMPARE(l.eyeWidth, kEyeW);
    QCOMPARE(l.eyeHeight, kEyeH);
    // Every corner of both eye images is black (outside the lens' reach of the eye image), the
    // lens centres are white (the wall).
    for (int eye = 0; eye < 2; ++eye) {
      for (double u : {0.01, 0.99})
        for (double v : {0.01, 0.99}) {
          const QPointF p = framePoint(l, eye, {u, v}, frame.height());
          const QRgb c = frame.pixel(int(p.x()), int(p.y()));
          QVERIFY2(qRed(c) < 8 && qGreen(c) < 8 && qBlue(c) < 8,
                   qPrintable(QString("eye %1 corner (%2, %3) is %4").arg(eye).arg(u).arg(v).arg(c, 0, 16)));
        }
      const QPointF c = framePoint(l, eye, LensDistortion(w.pass->profile()).lensCenter(eye), frame.height());
      QVERIFY(qGreen(frame.pixel(int(c.x()), int(c.y()))) > 240);
    }
    // The pass rendered both eyes' props.
    QVERIFY(w.pass->GetNumberOfRenderedProps() >= 2 * 3);
  }

  void straightLineBendsAsTheLensModelPredicts_data() {
    QTest::addColumn<double>("renderScale");
    QTest::newRow("full resolution") << 1.0;
    QTest::newRow("render_scale 0.5") << 0.5;
  }

  void straightLineBendsAsTheLensModelPredicts() {
    QFETCH(double, renderScale);
    HeadsetProfile p = viveProFor();
    p.renderScale = renderScale;
    HmdWindow w(p);
    const double stripX = 0.85;  // far off the lens centre (0.53): strongly bent
    test::addStripedWall(w.r.renderer(), kDistance, halfWindowWidth(), {stripX}, 6.0 / kEyeW);
    const QImage frame = w.grab();
    keep(frame, renderScale < 1 ? "bent_line_half" : "bent_line");
    QVERIFY2(w.pass->lastError().empty(), w.pass->lastError().c_str());
    const auto l = HmdDistortionPass::layout(p, frame.width(), frame.height());
    QCOMPARE(l.textureWidth, int(std::lround(kEyeW * renderScale)));
    const LensDistortion lens(p);
    double minX = 1e9, maxX = -1e9, worst = 0;
    for (int eye = 0; eye < 2; ++eye)
      for (double v = 0.2; v <= 0.801; v += 0.05) {
        const double u = panelXFor(lens, eye, stripX, v, 1);
        const QPointF predicted = framePoint(l, eye, {u, v}, frame.height());
        const int row = int(std::lround(predicted.y()));
        // Rows are pixel centres: re-predict for the row actually sampled.
        const double vRow = (frame.height() - 1 - row - l.eyeY + 0.5) / l.eyeHeight;
        const double x = framePoint(l, eye, {panelXFor(lens, eye, stripX, vRow, 1), vRow}, frame.height()).x();
        const double measured = darkCentroid(frame, row, x, 14, 1);
        worst = std::max(worst, std::abs(measured - x));
        QVERIFY2(std::abs(measured - x) < 2.0,
                 qPrintable(QString("eye %1 row %2: line at %3 px, model says %4").arg(eye).arg(row).arg(measured).arg(x)));
        if (eye == 0) minX = std::min(minX, measured), maxX = std::max(maxX, measured);
      }
    qInfo("straight line: bent by %.1f px across the rows, worst error against the model %.2f px", maxX - minX, worst);
    QVERIFY2(maxX - minX > 8.0, "the line should be visibly curved");
  }

  void chromaticEdgesShiftAsPredicted() {
    HeadsetProfile p = viveProFor();
    p.chroma[0] = 0.98, p.chroma[2] = 1.02;  // stronger than the preset, to measure it well
    HmdWindow w(p);
    const double stripX = 0.85;
    test::addStripedWall(w.r.renderer(), kDistance, halfWindowWidth(), {stripX}, 8.0 / kEyeW);
    const QImage frame = w.grab();
    keep(frame, "chromatic");
    const auto l = HmdDistortionPass::layout(p, frame.width(), frame.height());
    const LensDistortion lens(p);
    const int eye = 0;
    for (double v : {0.4, 0.5, 0.6}) {
      const int row = int(std::lround(framePoint(l, eye, {0.5, v}, frame.height()).y()));
      const double vRow = (frame.height() - 1 - row - l.eyeY + 0.5) / l.eyeHeight;
      double measured[3], predicted[3];
      for (int ch = 0; ch < 3; ++ch)
        predicted[ch] = framePoint(l, eye, {panelXFor(lens, eye, stripX, vRow, ch), vRow}, frame.height()).x();
      for (int ch = 0; ch < 3; ++ch) {
        measured[ch] = darkCentroid(frame, row, predicted[1], 16, ch);
        QVERIFY2(std::abs(measured[ch] - predicted[ch]) < 1.0,
                 qPrintable(QString("channel %1: %2 px, model %3").arg(ch).arg(measured[ch]).arg(predicted[ch])));
      }
      // Red is sampled nearer the lens centre, so red content lands farther out; blue nearer in.
      QVERIFY(measured[0] > measured[1] + 1.0 && measured[2] < measured[1] - 1.0);
      if (v == 0.5)
        qInfo("strip at x %.1f (green): red %+.2f px, blue %+.2f px (model %+.2f, %+.2f)", measured[1],
              measured[0] - measured[1], measured[2] - measured[1], predicted[0] - predicted[1],
              predicted[2] - predicted[1]);
    }
  }

  void eyesDifferByTheIpdParallax() {
    // No lens: the frame shows the eye images themselves.
    const HeadsetProfile p = undistorted(viveProFor());
    HmdWindow w(p);
    const double farZ = 2 * kDistance, s = halfWindowWidth();
    test::addRect(w.r.renderer(), -0.3 * s, 0.2 * s, kDistance, 0.06 * s, 0.06 * s, {1, 0, 0});  // on the plane
    test::addRect(w.r.renderer(), 0.3 * s * 2, -0.2 * s * 2, farZ, 0.06 * s * 2, 0.06 * s * 2, {0, 1, 0});
    const QImage frame = w.grab();
    keep(frame, "parallax");
    const auto l = HmdDistortionPass::layout(p, frame.width(), frame.height());
    auto red = [](QRgb c) { return qRed(c) > 128 && qGreen(c) < 64; };
    auto green = [](QRgb c) { return qGreen(c) > 128 && qRed(c) < 64; };
    const Blob redL = blob(frame, 0, kEyeW, red), redR = blob(frame, kEyeW, 2 * kEyeW, red);
    const Blob greenL = blob(frame, 0, kEyeW, green), greenR = blob(frame, kEyeW, 2 * kEyeW, green);
    QVERIFY(redL.count > 100 && redR.count > 100 && greenL.count > 100 && greenR.count > 100);
    const double redDisparity = (redR.x - kEyeW) - redL.x, greenDisparity = (greenR.x - kEyeW) - greenL.x;
    const double expected = StereoRig::predictedDisparity(p.ipdMm, kDistance, farZ, kFov, p.eyeAspect()) * kEyeW;
    qInfo("disparity: on the plane %.2f px, at twice the distance %.2f px (predicted %.2f px)", redDisparity,
          greenDisparity, expected);
    QVERIFY(std::abs(redDisparity) < 0.5);
    QVERIFY(std::abs(greenDisparity - expected) < 1.0);
    QVERIFY(std::abs(redR.y - redL.y) < 0.5 && std::abs(greenR.y - greenL.y) < 0.5);
    // Without the lens pass (straight into the window halves) the eyes are the same pictures.
    w.pass->setLensCorrection(false);
    const QImage direct = w.grab();
    w.pass->setLensCorrection(true);
    keep(direct, "parallax_direct");
    QCOMPARE(test::compareImages(direct, frame).maxChannelDiff, 0);
    // And where each eye sees it, absolutely (the eye cameras project as StereoRig says).
    for (int eye = 0; eye < 2; ++eye) {
      const EyeView view = StereoRig::eyeView(w.r.renderer()->GetActiveCamera(), p, eye, p.eyeAspect());
      const auto at = StereoRig::project(view, {0.6 * s, -0.4 * s, -farZ});
      const QPointF px = framePoint(l, eye, *at, frame.height());
      const Blob& g = eye == 0 ? greenL : greenR;
      QVERIFY2(std::abs(g.x - px.x()) < 1.0 && std::abs(g.y - px.y()) < 1.0,
               qPrintable(QString("eye %1: %2,%3 vs %4,%5").arg(eye).arg(g.x).arg(g.y).arg(px.x()).arg(px.y())));
    }
  }

  void volumeRendersInsideThePass() {
    // With no IPD and no lens each eye is the mono view: the ray-cast volume (IsoSurfaceShader)
    // must come out of the eye framebuffers as it does in a plain window of the eye's size.
    auto dataset = test::makeRenderScene(64);
    OffscreenRenderer mono(kEyeW, kEyeH);
    mono.setDataset(dataset);
    const QImage plain = toQImage(mono.grab());
    HeadsetProfile p = undistorted(viveProFor(0.0));  // 0: the camera's view angle
    p.ipdMm = 0.0;
    OffscreenRenderer hmd(2 * kEyeW, kEyeH);
    hmd.setDataset(dataset);
    hmd.renderer()->GetActiveCamera()->DeepCopy(mono.renderer()->GetActiveCamera());
    vtkNew<HmdDistortionPass> pass;
    pass->setProfile(p);
    pass->setDelegate(hmd.scene().shadowPass());  // as View3DHmd does: the eyes get the shadow map too
    hmd.renderer()->SetPass(pass);
    const QImage frame = toQImage(hmd.grab());
    hmd.renderer()->SetPass(hmd.scene().shadowPass());
    keep(plain, "volume_mono");
    keep(frame, "volume_hmd");
    QVERIFY2(pass->lastError().empty(), pass->lastError().c_str());
    const QImage bg = toQImage(OffscreenRenderer(kEyeW, kEyeH).grab());
    int anatomy = 0;
    for (int y = 0; y < kEyeH; ++y)
      for (int x = 0; x < kEyeW; ++x) {
        const QRgb a = plain.pixel(x, y), b = bg.pixel(x, y);
        anatomy += std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))}) > 30;
      }
    QVERIFY2(anatomy > 0.1 * kEyeW * kEyeH, "the mono view should show the scene");
    for (int eye = 0; eye < 2; ++eye) {
      const QImage half = frame.copy(eye * kEyeW, 0, kEyeW, kEyeH);
      const auto d = test::compareImages(half, plain, 40);
      qInfo("eye %d vs mono: mean difference %.3f, %.4f of the pixels differ", eye, d.meanAbsDiff, d.fractionDiffering);
      QVERIFY(d.meanAbsDiff < 1.0);
      QVERIFY(d.fractionDiffering < 0.005);
    }
  }

  void tooSmallWindowReportsAndFallsBack() {
    HmdWindow w(viveProFor());
    w.r.setSize(3, 3);
    test::addRect(w.r.renderer(), 0, 0, kDistance, 1000, 1000, {0, 0, 1});
    std::string reported;
    auto onError = vtkSmartPointer<vtkCallbackCommand>::New();
    onError->SetClientData(&reported);
    onError->SetCallback([](vtkObject*, unsigned long, void* self, void* text) {
      *static_cast<std::string*>(self) = static_cast<const char*>(text);
    });
    w.pass->AddObserver(vtkCommand::ErrorEvent, onError);
    const QImage frame = w.grab();
    QVERIFY2(w.pass->lastError().find("too small") != std::string::npos, w.pass->lastError().c_str());
    QVERIFY2(reported.find("too small") != std::string::npos, reported.c_str());
    // The mono view instead: the blue wall fills it.
    QVERIFY(qBlue(frame.pixel(1, 1)) > 200);
    // Back to a usable size: the error clears.
    w.r.setSize(2 * kEyeW, kEyeH);
    w.grab();
    QVERIFY(w.pass->lastError().empty());
    // A profile that does not validate (set in code, not read from a file) is refused the same way.
    HeadsetProfile broken = viveProFor();
    broken.screenWidthMm = 0;
    w.pass->setProfile(broken);
    const QImage mono = w.grab();
    QVERIFY2(w.pass->lastError().find("screen_width_mm") != std::string::npos, w.pass->lastError().c_str());
    QVERIFY(qBlue(mono.pixel(2, 2)) > 200);  // no black lens corners: the mono view
    w.pass->setProfile(viveProFor());
    w.grab();
    QVERIFY(w.pass->lastError().empty());
  }
};

QTEST_GUILESS_MAIN(TestHmdPass)
#include "test_hmd_pass.moc"
