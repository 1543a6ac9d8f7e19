// The 3D view and its VTK bridge under Xvfb + llvmpipe: what reaches the screen, not just what
// the VTK objects say. A synthetic 64^3 head: a red sphere (label 1) at the centre and a green box
// (label 2) on the patient's left (+x), so orientation mistakes move colours across the frame.
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QSettings>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QTest>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <vector>

#include <vtkAbstractVolumeMapper.h>
#include <vtkCamera.h>
#include <vtkDataSet.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include "ImageCompare.h"
#include "support/GuiTestMain.h"
#include "vtk_ext/VolumeScene.h"
#include "vtk_ext/ShadowMapPass.h"
#include "widgets/RenderingPanel.h"
#include "widgets/View3DWidget.h"
#include "widgets/VtkBridgeWidget.h"

using namespace fivrs;

using Direction = std::array<double, 9>;  // row-major, like ImageGeometry::direction
Q_DECLARE_METATYPE(Direction)

namespace {

constexpr Direction kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1};

// Anatomy in world (LPS mm) terms, sampled through the grid's own geometry: the same world scene
// whatever the direction matrix, so renders of differently oriented grids must match.
int labelAt(const Vec3& p) {
  if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] < 19.2 * 19.2) return 1;
  if (p[0] >= 20 && p[0] <= 29 && std::abs(p[1]) <= 6 && std::abs(p[2]) <= 6) return 2;
  return 0;
}

std::shared_ptr<Dataset> makeDataset(int n, bool withLabels, const Direction& dir = kIdentity) {
  ImageGeometry g;
  g.dims = {n, n, n};
  const double s = 64.0 / n;  // always a 64 mm cube, centred on the LPS origin
  g.spacing = {s, s, s};
  g.direction = dir;
  const double h = 0.5 * (n - 1) * s;
  for (int r = 0; r < 3; ++r) g.origin[r] = -(dir[r * 3] + dir[r * 3 + 1] + dir[r * 3 + 2]) * h;
  auto d = std::make_shared<Dataset>();
  d->id = d->name = "synthetic";
  d->modality = "CT";
  d->format = "demo";
  d->image = std::make_shared<Volume>(g, ScalarType::Int16);
  int16_t* ct = d->image->data<int16_t>();
  uint8_t* lab = nullptr;
  if (withLabels) {
    d->segmentation = std::make_shared<Segmentation>(g, 1);
    lab = d->segmentation->layer(0).data<uint8_t>();
  }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int l = labelAt(g.indexToPhysical({double(i), double(j), double(k)}));
        const std::size_t v = g.linearIndex(i, j, k);
        ct[v] = static_cast<int16_t>(l == 1 ? 1200 : l == 2 ? 500 : -1000);
        if (lab) lab[v] = static_cast<uint8_t>(l);
      }
  if (withLabels) {
    Segment sphere, box;
    sphere.id = "Segment_1", sphere.name = "Sphere", sphere.color = {0.9, 0.15, 0.1};
    box.id = "Segment_2", box.name = "Box", box.labelValue = 2, box.color = {0.1, 0.8, 0.2};
    d->segmentation->segments() = {sphere, box};
  }
  return d;
}

// Red hue at any brightness: the sphere's side away from the key light is dark but still red.
bool isRed(QRgb c) { return qRed(c) > 40 && qRed(c) > 2 * qGreen(c) && qRed(c) > 2 * qBlue(c); }
bool isGreen(QRgb c) {
  return qGreen(c) > 70 && qGreen(c) > 1.6 * qRed(c) && qGreen(c) > 1.4 * qBlue(c);
}

struct PixelStats {
  int changed = 0, red = 0, green = 0;
  double redX = 0, redY = 0, greenX = 0;
  double changedFraction(const QImage& im) const {
    return double(changed) / (im.width() * im.height());
  }
};

// Pixels that differ from the empty view: the background gradient and the orientation marker
// are identical in both, so only the volume (and crosshair) count.
PixelStats stats(const QImage& img, const QImage& background) {
  PixelStats s;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb c = img.pixel(x, y), b = background.pixel(x, y);
      const int d = std::max({std::abs(qRed(c) - qRed(b)), std::abs(qGreen(c) - qGreen(b)),
                              std::abs(qBlue(c) - qBlue(b))});
      if (d <= 30) continue;
      ++s.changed;
      if (isRed(c)) { ++s.red; s.redX += x; s.redY += y; }
      if (isGreen(c)) { ++s.green; s.greenX += x; }
    }
  if (s.red) { s.redX /= s.red; s.redY /= s.red; }
  if (s.green) s.greenX /= s.green;
  return s;
}

// World point -> Qt pixel (origin top-left).
QPointF project(vtkRenderer* ren, const Vec3& p, int height) {
  ren->SetWorldPoint(p[0], p[1], p[2], 1.0);
  ren->WorldToDisplay();
  const double* d = ren->GetDisplayPoint();
  return {d[0], height - 1 - d[1]};
}

double meanDiff(const QImage& a, const QImage& b) { return test::compareImages(a, b).meanAbsDiff; }

int maxChannelDiff(QRgb a, QRgb b) {
  return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))});
}

// FIVRS_TEST_ARTIFACTS=<dir> keeps the interesting frames for a human to look at.
void keep(const QImage& img, const char* name) {
  const QString dir = qEnvironmentVariable("FIVRS_TEST_ARTIFACTS");
  if (!dir.isEmpty()) img.save(QDir(dir).filePath(QString("view3d_%1.png").arg(name)));
}

}  // namespace

class TestView3D : public QObject {
  Q_OBJECT
 private:
  std::unique_ptr<View3DWidget> view_;
  std::shared_ptr<Dataset> labels_;
  QImage background_, reference_;

  QImage grab() { return view_->grabRendered(); }
  // Every test function starts from the labels view, so each one also runs alone (-functions).
  void showLabels() {
    if (background_.isNull()) {
      view_->setDataset(nullptr);
      background_ = grab();
    }
    if (view_->dataset() != labels_) view_->setDataset(labels_);
    if (reference_.isNull()) reference_ = grab();
  }

 private slots:
  void initTestCase() {
    labels_ = makeDataset(64, true);
    view_ = std::make_unique<View3DWidget>();
    view_->resize(400, 400);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
    QTRY_COMPARE(view_->bridge()->size(), QSize(400, 400));
  }

  void emptyViewRendersBackground() {
    int frames = 0;
    connect(view_.get(), &View3DWidget::frameRendered, this, [&] { ++frames; });
    view_->setDataset(nullptr);
    view_->updateSegmentAppearance();
    view_->resetCamera();
    background_ = grab();
    QCOMPARE(background_.size(), QSize(400, 400));
    QVERIFY(frames >= 1);
    QCOMPARE(view_->scene().mode(), VolumeScene::Mode::Empty);
    // Gradient: darker at the bottom than at the top, and opaque (alpha forced to 1).
    const QRgb top = background_.pixel(200, 5), bottom = background_.pixel(200, 394);
    QVERIFY2(qBlue(top) > qBlue(bottom) + 20, "expected a vertical gradient");
    QCOMPARE(qAlpha(view_->bridge()->grabFramebuffer().pixel(200, 200)), 255);
    disconnect(view_.get(), &View3DWidget::frameRendered, this, nullptr);
  }

  void rendersLabels() {
    view_->setDataset(labels_);
    QCOMPARE(view_->scene().mode(), VolumeScene::Mode::Labels);
    reference_ = grab();
    keep(reference_, "labels");
    const PixelStats s = stats(reference_, background_);
    qInfo("anatomy %.1f %% of the frame, red %d px, green %d px",
          100 * s.changedFraction(reference_), s.red, s.green);
    QVERIFY(s.changedFraction(reference_) > 0.05);
    QVERIFY(s.red > 0.03 * 400 * 400);
    QVERIFY(s.green > 200);
    // Seen from anterior, the patient's left (+x, the box) is on the screen's right.
    QVERIFY2(s.greenX > s.redX + 60, "box should appear right of the sphere");
  }

  void hidingSegmentRemovesIt() {
    showLabels();
    Segment& sphere = labels_->segmentation->segments()[0];
    sphere.visible3D = false;
    view_->updateSegmentAppearance();
    const QImage hidden = grab();
    const PixelStats s = stats(hidden, background_);
    QCOMPARE(s.red, 0);
    QVERIFY(s.green > 200);  // the other segment is untouched
    QVERIFY(meanDiff(hidden, reference_) > 5);
    sphere.visible3D = true;
    view_->updateSegmentAppearance();
    QVERIFY(meanDiff(grab(), reference_) < 0.1);
  }

  void appearanceEditKeepsTexture() {
    showLabels();
    grab();  // the labels are in the texture now
    UploadStats before = view_->scene().uploader().stats();
    // Proof that updateSegmentAppearance does not upload the labels again: voxels changed behind
    // the view's back (no updateVoxels) stay invisible through an appearance edit.
    uint8_t* lab = labels_->segmentation->layer(0).data<uint8_t>();
    const std::vector<uint8_t> saved(lab, lab + labels_->segmentation->layer(0).voxelCount());
    std::replace(lab, lab + saved.size(), uint8_t(2), uint8_t(0));  // erase the box in memory
    labels_->segmentation->segments()[1].opacity = 0.99;
    view_->updateSegmentAppearance();
    QVERIFY(stats(grab(), background_).green > 200);  // still drawn from the old texture
    const UploadStats& after = view_->scene().uploader().stats();
    QCOMPARE(after.partialUploads, before.partialUploads);
    QCOMPARE(after.fullUploads, before.fullUploads);
    // The control: telling the view where voxels changed shows the edit, uploading only that box.
    const VoxelBox boxLabel{{49, 22, 22}, {61, 41, 41}};  // around the green box (x 20..29 mm)
    view_->updateVoxels(boxLabel);
    QCOMPARE(stats(grab(), background_).green, 0);
    QCOMPARE(after.partialUploads, before.partialUploads + 1);
    QCOMPARE(after.fullUploads, before.fullUploads);
    QVERIFY(after.partialBytes - before.partialBytes < 64u * 64 * 64 * 4 / 8);
    std::copy(saved.begin(), saved.end(), lab);
    labels_->segmentation->segments()[1].opacity = 1.0;
    view_->updateSegmentAppearance();
    view_->updateVoxels(boxLabel);
    QVERIFY(meanDiff(grab(), reference_) < 0.1);
  }

  void opacityZeroHides() {
    showLabels();
    Segment& sphere = labels_->segmentation->segments()[0];
    sphere.opacity = 0.0;
    view_->updateSegmentAppearance();
    QCOMPARE(stats(grab(), background_).red, 0);
    sphere.opacity = 0.4;  // translucent: still there, but not the opaque picture
    view_->updateSegmentAppearance();
    const QImage half = grab();
    keep(half, "sphere_translucent");
    QVERIFY(stats(half, background_).red > 0);
    QVERIFY(meanDiff(half, reference_) > 1);
    sphere.opacity = 1.0;
    view_->updateSegmentAppearance();
    QVERIFY(meanDiff(grab(), reference_) < 0.1);
  }

  void colourEditApplies() {
    showLabels();
    Segment& sphere = labels_->segmentation->segments()[0];
    sphere.color = {0.1, 0.8, 0.2};  // now green like the box
    view_->updateSegmentAppearance();
    const PixelStats s = stats(grab(), background_);
    QCOMPARE(s.red, 0);
    QVERIFY(s.green > 0.03 * 400 * 400);
    sphere.color = {0.9, 0.15, 0.1};
    view_->updateSegmentAppearance();
    QVERIFY(meanDiff(grab(), reference_) < 0.1);
  }

  void resetCameraCentresVolume() {
    showLabels();
    vtkCamera* cam = view_->renderer()->GetActiveCamera();
    cam->Azimuth(60);
    cam->Elevation(30);
    cam->Dolly(1.6);
    view_->render();
    const QImage rotated = grab();
    keep(rotated, "rotated");
    QVERIFY(meanDiff(rotated, reference_) > 3);
    view_->resetCamera();
    const QImage img = grab();
    QVERIFY(meanDiff(img, reference_) < 0.1);
    double dop[3], up[3];
    cam->GetDirectionOfProjection(dop);
    cam->GetViewUp(up);
    QVERIFY(std::abs(dop[1] - 1.0) < 1e-9);  // looking from anterior toward posterior (+y)
    QVERIFY(std::abs(up[2] - 1.0) < 1e-9);   // superior up
    const auto b = view_->scene().bounds();
    const Vec3 centre{(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2};
    const QPointF c = project(view_->renderer(), centre, img.height());
    QVERIFY2(std::abs(c.x() - 199.5) < 1.5 && std::abs(c.y() - 199.5) < 1.5,
             qPrintable(QString("centre projects to %1,%2").arg(c.x()).arg(c.y())));
    const PixelStats s = stats(img, background_);  // the sphere sits at the volume centre
    QVERIFY(std::abs(s.redX - 199.5) < 3 && std::abs(s.redY - 199.5) < 3);
    // The whole volume is in view: its corners project inside the frame.
    for (int corner = 0; corner < 8; ++corner) {
      const QPointF p = project(view_->renderer(),
                                {b[corner & 1], b[2 + ((corner >> 1) & 1)], b[4 + (corner >> 2)]},
                                img.height());
      QVERIFY(p.x() >= 0 && p.x() < 400 && p.y() >= 0 && p.y() < 400);
    }
  }

  void mouseAndKeysDriveCamera() {
    showLabels();
    QWidget* w = view_->bridge();
    vtkCamera* cam = view_->renderer()->GetActiveCamera();
    const double d0 = cam->GetDistance();
    QTest::mousePress(w, Qt::LeftButton, {}, QPoint(200, 200));
    QMouseEvent move(QEvent::MouseMove, QPointF(260, 200), w->mapToGlobal(QPointF(260, 200)),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w, &move);
    QTest::mouseRelease(w, Qt::LeftButton, {}, QPoint(260, 200));
    double dop[3];
    cam->GetDirectionOfProjection(dop);
    QVERIFY2(std::abs(dop[1] - 1.0) > 1e-3, "left drag should rotate the camera");
    QWheelEvent wheel(QPointF(200, 200), w->mapToGlobal(QPointF(200, 200)), QPoint(),
                      QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &wheel);
    QVERIFY2(cam->GetDistance() < d0 - 1e-6, "wheel forward should zoom in");
    QTest::keyClick(w, Qt::Key_R);
    cam->GetDirectionOfProjection(dop);
    QVERIFY(std::abs(dop[1] - 1.0) < 1e-9);
    QVERIFY(std::abs(cam->GetDistance() - d0) < 1e-6);
    QTest::keyClick(w, Qt::Key_3);  // VTK's stereo toggle must stay disabled
    QVERIFY(meanDiff(grab(), reference_) < 0.1);
  }

  void crosshairDrawsWhereItProjects() {
    showLabels();
    const Vec3 corner{-25, 0, 25};  // patient right, superior: empty space in the frame
    view_->setCrosshair(corner);
    QVERIFY(view_->crosshairVisible());
    QImage img = grab();
    const QPoint p = project(view_->renderer(), corner, img.height()).toPoint();
    auto changedNear = [&](const QImage& a, QPoint at) {
      int n = 0;
      for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx)
          n += a.pixel(at + QPoint(dx, dy)) != reference_.pixel(at + QPoint(dx, dy));
      return n;
    };
    keep(img, "crosshair_corner");
    QVERIFY2(changedNear(img, p) >= 5, "crosshair not drawn at its projection");
    // Far from the marker nothing else changed.
    QVERIFY(test::compareImages(img, reference_, 40).fractionDiffering < 0.01);
    // Inside the opaque sphere it still shows: it is drawn on top.
    view_->setCrosshair({0, 0, 0});
    img = grab();
    keep(img, "crosshair_centre");
    QVERIFY(changedNear(img, QPoint(200, 200)) >= 5);
    view_->setCrosshairVisible(false);
    QVERIFY(meanDiff(grab(), reference_) < 0.1);
  }

  void directionMatrixIsHonoured_data() {
    QTest::addColumn<Direction>("direction");
    QTest::newRow("flip x and y (det -1 per axis pair)") << Direction{-1, 0, 0, 0, -1, 0, 0, 0, 1};
    QTest::newRow("mirror x (det -1)") << Direction{-1, 0, 0, 0, 1, 0, 0, 0, 1};
    QTest::newRow("rotate 90 about S") << Direction{0, -1, 0, 1, 0, 0, 0, 0, 1};
  }
  void directionMatrixIsHonoured() {
    showLabels();
    QFETCH(Direction, direction);
    auto ds = makeDataset(64, true, direction);
    view_->setDataset(ds);
    const auto b = view_->scene().bounds();
    for (int e = 0; e < 6; ++e) QVERIFY(std::abs(std::abs(b[e]) - 31.5) < 1e-6);
    const QImage img = grab();
    const test::ImageDiff d = test::compareImages(img, reference_);
    qInfo("vs identity grid: mean %.2f, %.2f %% differ", d.meanAbsDiff, 100 * d.fractionDiffering);
    QVERIFY(d.meanAbsDiff < 1.0 && d.fractionDiffering < 0.005);
    const PixelStats s = stats(img, background_);
    QVERIFY2(s.green > 200 && s.greenX > s.redX + 60, "box must stay on the patient's left");
    view_->setDataset(labels_);
  }

  void ctOnlyRendersBone() {
    showLabels();
    auto ct = makeDataset(64, false);
    view_->setDataset(ct);
    QCOMPARE(view_->scene().mode(), VolumeScene::Mode::Dvr);  // no segments: the CT, bone preset
    const QImage img = grab();
    keep(img, "ct_bone");
    const PixelStats s = stats(img, background_);
    QVERIFY(s.changedFraction(img) > 0.05);
    const QRgb c = img.pixel(200, 200);  // ivory: warm and bright, not a label colour
    QVERIFY(qRed(c) > 120 && qRed(c) >= qBlue(c));
    view_->setDataset(nullptr);
    QVERIFY(meanDiff(grab(), background_) < 0.1);
    view_->setDataset(labels_);
  }

  void nullDatasetIsSafe() {
    VolumeScene standalone;
    standalone.updateSegmentAppearance();
    standalone.updateVoxels({{0, 0, 0}, {3, 3, 3}});
    RenderSettings s;
    s.sampleDistance = 0.3;
    standalone.setSettings(s);
    QCOMPARE(standalone.bounds()[0] > standalone.bounds()[1], true);
    standalone.setDataset(labels_);
    QCOMPARE(standalone.sampleDistance(), 0.3);  // a chosen distance survives a new dataset
    s.sampleDistance = 0;
    standalone.setSettings(s);
    QCOMPARE(standalone.sampleDistance(), 0.5);  // default: half the 1 mm spacing
    standalone.setDataset(nullptr);
    QCOMPARE(standalone.volume()->GetVisibility(), 0);
    view_->updateVoxels({{0, 0, 0}, {100, 100, 100}});  // clamped to the grid, harmless

    // A view that goes away releases the dataset and tears down cleanly, shown or never shown.
    auto ds = makeDataset(32, true);
    {
      View3DWidget hiddenView;
      hiddenView.setDataset(ds);
    }
    {
      View3DWidget neverShown;  // grabbing renders offscreen, without a window
      neverShown.resize(120, 120);
      neverShown.setDataset(ds);
      const QImage img = neverShown.grabRendered();
      QCOMPARE(img.size(), QSize(120, 120));
      QVERIFY(stats(img, img.copy(0, 0, 1, 1).scaled(img.size())).red > 100);  // vs. its corner
    }
    {
      View3DWidget shown;
      shown.resize(200, 200);
      shown.show();
      QVERIFY(QTest::qWaitForWindowExposed(&shown));
      shown.setDataset(ds);
      shown.setCrosshair({0, 0, 0});
      QVERIFY(!shown.grabRendered().isNull());
    }
    QCOMPARE(ds.use_count(), 1L);
  }

  void survivesReparenting() {
    // Moving a view to another window may recreate Qt's context under VTK's objects.
    QWidget first, second;
    first.resize(240, 240);
    second.resize(240, 240);
    auto* view = new View3DWidget(&first);
    view->resize(240, 240);
    first.show();
    QVERIFY(QTest::qWaitForWindowExposed(&first));
    view->setDataset(labels_);
    const QImage before = view->grabRendered();
    QImage black(before.size(), QImage::Format_RGB32);
    black.fill(Qt::black);
    QVERIFY(stats(before, black).red > 1000);
    view->setParent(&second);
    view->show();
    second.show();
    QVERIFY(QTest::qWaitForWindowExposed(&second));
    const QImage after = view->grabRendered();
    QVERIFY(meanDiff(before, after) < 0.1);
  }

  void timing() {
    // Reported, never asserted (STACK.md): llvmpipe speed depends on the machine and its load.
    QElapsedTimer t;
    auto msPerFrame = [&](int frames) {
      t.restart();
      for (int i = 0; i < frames; ++i) grab();
      return t.nsecsElapsed() / 1e6 / frames;
    };
    view_->setDataset(nullptr);
    qInfo("empty view, 400x400: %.1f ms per grabbed frame", msPerFrame(5));
    for (int n : {64, 200}) {
      auto ds = makeDataset(n, true);
      view_->setDataset(ds);
      const double first = msPerFrame(1), steady = msPerFrame(3);
      ds->segmentation->segments()[0].visible3D = false;  // rays now cross the whole volume
      view_->updateSegmentAppearance();
      const double edit = msPerFrame(1), edited = msPerFrame(3);
      // What a texture re-upload costs, for comparison with the edit above.
      view_->scene().volume()->GetMapper()->GetDataSetInput()->Modified();
      const double reupload = msPerFrame(1);
      qInfo("%d^3 labels, 400x400: first frame %.0f ms, then %.0f ms; sphere hidden: first %.0f "
            "ms, then %.0f ms; after Modified() (re-upload) %.0f ms",
            n, first, steady, edit, edited, reupload);
    }
    view_->setDataset(labels_);
  }

  void renderSettingsApplyAndAreRememberedPerDataset() {
    showLabels();
    const RenderSettings defaults = view_->renderSettings().get();
    RenderSettings flat = defaults;
    flat.smoothingN = 0;
    flat.shadows = false;
    flat.background = Background::Black;
    view_->renderSettings().set(flat);
    const QImage img = grab();
    QVERIFY(meanDiff(img, reference_) > 1.0);
    QCOMPARE(qRed(img.pixel(200, 5)) + qGreen(img.pixel(200, 5)) + qBlue(img.pixel(200, 5)), 0);
    QVERIFY(QSettings().contains(View3DWidget::settingsKey(*labels_)));
    // Another data set keeps its own settings (here: none saved yet, so the current ones) ...
    auto other = makeDataset(32, true);
    other->sourcePath = "elsewhere.nrrd";
    view_->setDataset(other);
    RenderSettings mine = view_->renderSettings().get();
    mine.lighting = Lighting::Matcap;
    view_->renderSettings().set(mine);
    // ... and coming back restores what was chosen for the first one.
    view_->setDataset(labels_);
    QVERIFY(view_->renderSettings().get() == flat);
    view_->setDataset(other);
    QCOMPARE(view_->renderSettings().get().lighting, Lighting::Matcap);
    // Not remembering: nothing is written.
    view_->setRememberSettings(false);
    auto third = makeDataset(32, true);
    third->sourcePath = "third.nrrd";
    view_->setDataset(third);
    view_->renderSettings().set(defaults);
    QVERIFY(!QSettings().contains(View3DWidget::settingsKey(*third)));
    view_->setRememberSettings(true);
    view_->setDataset(labels_);
    view_->renderSettings().set(defaults);
    QVERIFY(meanDiff(grab(), reference_) < 0.1);
  }

  void carvingUpdatesOnlyTheBox() {
    showLabels();
    auto ds = makeDataset(64, true);
    view_->setDataset(ds);
    const QImage before = grab();
    view_->scene().uploader().resetStats();
    // Drill a 6 mm hole into the front of the sphere (anterior: -y), as the simulator would.
    ds->occupancy = std::make_shared<Volume>(ds->geometry(), ScalarType::UInt8);
    std::fill(ds->occupancy->bytes().begin(), ds->occupancy->bytes().end(), uint8_t(255));
    VoxelBox box;
    const ImageGeometry& g = ds->geometry();
    for (int k = 0; k < 64; ++k)
      for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) {
          const Vec3 p = g.indexToPhysical({double(i), double(j), double(k)});
          if (p[0] * p[0] + (p[1] + 19) * (p[1] + 19) + p[2] * p[2] < 36) {
            ds->occupancy->data<uint8_t>()[g.linearIndex(i, j, k)] = 0;
            box.merge({{i, j, k}, {i, j, k}});
          }
        }
    view_->updateVoxels(box);
    const QImage after = grab();
    keep(after, "carved");
    const UploadStats& st = view_->scene().uploader().stats();
    QCOMPARE(st.fullUploads, std::uint64_t(0));
    QCOMPARE(st.partialUploads, std::uint64_t(1));
    QVERIFY(st.partialBytes < 64u * 64 * 64 * 4 / 20);
    // The hole shows in the middle of the frame and nowhere far from it.
    QVERIFY(maxChannelDiff(after.pixel(200, 200), before.pixel(200, 200)) > 10);
    QVERIFY(test::compareImages(after.copy(0, 0, 400, 120), before.copy(0, 0, 400, 120), 8).fractionDiffering == 0);
    view_->setDataset(labels_);
  }

  void renderingPanelIsAViewOnTheSettings() {
    showLabels();
    RenderingPanel panel(view_.get());
    panel.resize(320, 640);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    auto* n = panel.findChild<QSpinBox*>();
    QVERIFY(n);
    QCOMPARE(n->value(), view_->renderSettings().get().smoothingN);
    n->setValue(1);  // widget -> model
    QCOMPARE(view_->renderSettings().get().smoothingN, 1);
    RenderSettings s = view_->renderSettings().get();
    s.smoothingN = 4;
    s.shadows = false;
    view_->renderSettings().set(s);  // model -> widget
    QCOMPARE(n->value(), 4);
    QCheckBox* shadows = nullptr;
    for (QCheckBox* c : panel.findChildren<QCheckBox*>())
      if (c->text() == "Shadows") shadows = c;
    QVERIFY(shadows && !shadows->isChecked());
    shadows->click();
    QVERIFY(view_->renderSettings().get().shadows);
    // The shadow method: ray-marched by default, the shadow map on demand.
    QComboBox* method = nullptr;
    for (QComboBox* c : panel.findChildren<QComboBox*>())
      if (c->findData(int(ShadowMethod::RayMarched)) >= 0 && c->count() == 2 && c->itemText(0).contains("map")) method = c;
    QVERIFY(method);
    QCOMPARE(method->currentData().toInt(), int(ShadowMethod::RayMarched));
    const QImage marched = grab();
    method->setCurrentIndex(method->findData(int(ShadowMethod::Map)));
    emit method->activated(method->currentIndex());
    QCOMPARE(view_->renderSettings().get().shadowMethod, ShadowMethod::Map);
    // The map is made inside the widget's own framebuffer too: the same shadows, give or take.
    const QImage mapped = grab();
    keep(mapped, "shadow_map");
    QVERIFY(static_cast<ShadowMapPass*>(view_->scene().shadowPass())->mapSize() > 0);
    QVERIFY2(meanDiff(mapped, marched) < 3.0, qPrintable(QString("map vs ray-marched: %1").arg(meanDiff(mapped, marched))));
    QVERIFY(meanDiff(mapped, background_) > 5.0);
    // The transfer-function editor: a click adds a point, which makes the preset "edited".
    auto* tf = panel.findChild<TransferFunctionEditor*>();
    QVERIFY(tf);
    QComboBox* mode = panel.findChildren<QComboBox*>().first();
    mode->setCurrentIndex(2);
    emit mode->activated(2);
    QCOMPARE(view_->renderSettings().get().mode, RenderMode::Dvr);
    QCOMPARE(view_->scene().mode(), VolumeScene::Mode::Dvr);
    const std::size_t points = tf->points().size();
    QTest::mouseClick(tf, Qt::LeftButton, {}, QPoint(tf->width() / 2, tf->height() / 2));
    QCOMPARE(view_->renderSettings().get().transfer.size(), points + 1);
    keep(panel.grab().toImage(), "rendering_panel");
    // A label-only data set offers no CT modes.
    auto segOnly = makeDataset(32, true);
    segOnly->modality = "SEG";
    segOnly->image = std::make_shared<Volume>(segOnly->segmentation->layer(0));
    view_->setDataset(segOnly);
    auto* model = qobject_cast<QStandardItemModel*>(mode->model());
    QVERIFY(model->item(0)->isEnabled());
    QVERIFY(!model->item(2)->isEnabled());
    QCOMPARE(view_->scene().mode(), VolumeScene::Mode::Labels);
    view_->setDataset(labels_);
    view_->renderSettings().set(RenderSettings{});
    QVERIFY(meanDiff(grab(), reference_) < 0.1);
  }

  void baselineImage() {
    for (Segment& s : labels_->segmentation->segments()) s.visible3D = true, s.opacity = 1.0;
    view_->setDataset(labels_);
    view_->updateSegmentAppearance();
    view_->resize(300, 300);
    QTRY_COMPARE(view_->bridge()->size(), QSize(300, 300));
    view_->resetCamera();
    const QImage img = grab();
    QCOMPARE(img.size(), QSize(300, 300));
    FIVRS_COMPARE_BASELINE(img, "view3d_labels");
  }

  void cleanupTestCase() { view_.reset(); }
};

FIVRS_GUI_TEST_MAIN(TestView3D)

#include "test_view3d.moc"
