// The renderer behind the 3D view and fivrs-cli render, under Xvfb + llvmpipe: baselines for each
// look, carving that changes exactly the pixels behind the burr, and the partial-upload path
// proven by counting what goes to the GPU (and its Modified() fallback drawing the same).
//
// FIVRS_TEST_ARTIFACTS=<dir> keeps the frames for a human to look at.
#include <QDir>
#include <QImage>
#include <QTest>

#include <cmath>

#include <vtkRenderer.h>

#include "ImageCompare.h"
#include "support/RenderTestScene.h"
#include "render/CtPresets.h"
#include "vtk_ext/OffscreenRenderer.h"

using namespace fivrs;

namespace {

constexpr int kSize = 256;

QImage toQImage(const RgbImage& f) {
  QImage img(f.width, f.height, QImage::Format_RGB888);
  for (int y = 0; y < f.height; ++y)
    std::memcpy(img.scanLine(y), f.rgb.data() + std::size_t(y) * f.width * 3, std::size_t(f.width) * 3);
  return img.convertToFormat(QImage::Format_RGB32);
}

void keep(const QImage& img, const char* name) {
  const QString dir = qEnvironmentVariable("FIVRS_TEST_ARTIFACTS");
  if (!dir.isEmpty()) img.save(QDir(dir).filePath(QString("render_%1.png").arg(name)));
}

double meanDiff(const QImage& a, const QImage& b) { return test::compareImages(a, b).meanAbsDiff; }

int maxChannelDiff(QRgb a, QRgb b) {
  return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))});
}

int luma(QRgb c) { return (299 * qRed(c) + 587 * qGreen(c) + 114 * qBlue(c)) / 1000; }

// World point -> pixel (origin top-left).
QPointF project(vtkRenderer* ren, const Vec3& p) {
  ren->SetWorldPoint(p[0], p[1], p[2], 1.0);
  ren->WorldToDisplay();
  const double* d = ren->GetDisplayPoint();
  return {d[0], kSize - 1 - d[1]};
}

RenderSettings look(int smoothing, bool shadows) {
  RenderSettings s;
  s.smoothingN = smoothing;
  s.shadows = shadows;
  return s;
}

}  // namespace

class TestVolumeRender : public QObject {
  Q_OBJECT
 private:
  std::unique_ptr<OffscreenRenderer> r_;
  std::shared_ptr<Dataset> scene_;
  QImage background_;

  QImage grab() { return toQImage(r_->grab()); }
  QImage show(const RenderSettings& s) {
    r_->setSettings(s);
    return grab();
  }
  // A fresh copy of the scene (tests that carve must not change the shared one).
  void reset(int n = 96) {
    scene_ = test::makeRenderScene(n);
    r_->setSettings(RenderSettings{});
    r_->setDataset(scene_);
  }

 private slots:
  void initTestCase() {
    std::string why;
    if (!OffscreenRenderer::displayAvailable(&why)) QFAIL(why.c_str());
    r_ = std::make_unique<OffscreenRenderer>(kSize, kSize);
    r_->setDataset(nullptr);
    background_ = grab();
    reset();
  }

  void emptySceneIsBackground() {
    OffscreenRenderer empty(kSize, kSize);
    empty.setDataset(nullptr);
    QCOMPARE(empty.scene().mode(), VolumeScene::Mode::Empty);
    empty.scene().updateSegmentAppearance();
    empty.scene().updateVoxels({{0, 0, 0}, {5, 5, 5}});
    empty.setSettings(look(5, true));
    QVERIFY(meanDiff(toQImage(empty.grab()), background_) < 0.01);
    const auto b = empty.scene().bounds();
    QVERIFY(b[0] > b[1]);
  }

  void labelsBaseline() {
    reset();
    QCOMPARE(r_->scene().mode(), VolumeScene::Mode::Labels);
    const QImage img = show(RenderSettings{});
    keep(img, "labels");
    // The ball is red and sits in the middle left, the wall fills much of the frame.
    const QPointF ball = project(r_->renderer(), {-4, -17, 4});
    const QRgb c = img.pixel(ball.toPoint());
    QVERIFY2(qRed(c) > 120 && qRed(c) > 2 * qGreen(c), "the ball should be red where it projects");
    QVERIFY(test::compareImages(img, background_, 30).fractionDiffering > 0.15);
    FIVRS_COMPARE_BASELINE(img, "render_labels");
  }

  void smoothingChangesNormalsAndBothMethodsAgree() {
    reset();
    const QImage off = show(look(0, false));
    const QImage fast = show(look(3, false));
    RenderSettings fivrs = look(3, false);
    fivrs.smoothingMethod = SmoothingMethod::Fivrs;
    const QImage slow = show(fivrs);
    keep(off, "smoothing_off");
    keep(fast, "smoothing_fast3");
    keep(slow, "smoothing_fivrs3");
    qInfo("off vs fast %.2f, off vs FIVRS %.2f, fast vs FIVRS %.3f", meanDiff(off, fast), meanDiff(off, slow),
          meanDiff(fast, slow));
    QVERIFY(meanDiff(off, fast) > 0.5);
    // The fast method is the FIVRS average computed ahead: the same normals up to 8-bit rounding.
    const test::ImageDiff same = test::compareImages(fast, slow, 12);
    QVERIFY2(same.meanAbsDiff < 0.25 && same.fractionDiffering < 0.003,
             qPrintable(QString("fast vs FIVRS: mean %1, %2 % differ").arg(same.meanAbsDiff).arg(100 * same.fractionDiffering)));
    // Smoothing moves shading only, never the silhouette.
    QCOMPARE(test::compareImages(off, background_, 30).fractionDiffering,
             test::compareImages(fast, background_, 30).fractionDiffering);
    FIVRS_COMPARE_BASELINE(off, "render_smoothing_off");
    FIVRS_COMPARE_BASELINE(fast, "render_smoothing_3");
  }

  void shadowsDarkenWhatTheBallHides() {
    reset();
    const QImage lit = show(look(3, false));
    const QImage shadowed = show(look(3, true));
    keep(shadowed, "shadows");
    QVERIFY(meanDiff(lit, shadowed) > 0.5);
    // Light from the upper left: the ball's shadow falls on the wall to its lower right.
    const QPointF inShadow = project(r_->renderer(), {6, 9, -6});
    QVERIFY2(luma(shadowed.pixel(inShadow.toPoint())) + 25 < luma(lit.pixel(inShadow.toPoint())),
             "the wall behind the ball should be in its shadow");
    // Shadows only darken.
    int brighter = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) brighter += luma(shadowed.pixel(x, y)) > luma(lit.pixel(x, y)) + 2;
    QCOMPARE(brighter, 0);
    FIVRS_COMPARE_BASELINE(shadowed, "render_shadows");
    RenderSettings soft = look(3, true);
    soft.shadowSoftness = 1.0;
    RenderSettings hard = soft;
    hard.shadowSoftness = 0.0;
    QVERIFY(meanDiff(show(soft), show(hard)) > 0.05);
  }

  void carvingChangesOnlyThePixelsBehindTheBurr() {
    reset();
    const RenderSettings s = look(3, false);  // shadows would move pixels elsewhere (correctly)
    const QImage before = show(s);
    r_->scene().uploader().resetStats();
    const Vec3 burr{-4, -15, 4};  // on the ball's front surface
    const double radius = 4.0;
    r_->scene().updateVoxels(test::carveSphere(*scene_, burr, radius));
    const QImage after = grab();
    keep(after, "carved");
    const UploadStats& st = r_->scene().uploader().stats();
    QCOMPARE(st.partialUploads, std::uint64_t(1));
    QCOMPARE(st.fullUploads, std::uint64_t(0));
    QCOMPARE(st.fallbacks, std::uint64_t(0));
    // The screen disc of the burr, grown by what a removed voxel reaches: its fractional rim (1
    // voxel) and the normals around it (blur radius 1 + central differences 1).
    const double voxel = scene_->geometry().spacing[0];
    const QPointF c = project(r_->renderer(), burr);
    const QPointF edge = project(r_->renderer(), {burr[0] + radius + 3 * voxel, burr[1], burr[2]});
    const QPointF burrEdge = project(r_->renderer(), {burr[0] + radius, burr[1], burr[2]});
    const double discPx = QLineF(c, edge).length() + 1.5, burrPx = QLineF(c, burrEdge).length();
    int inside = 0, outside = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        if (maxChannelDiff(before.pixel(x, y), after.pixel(x, y)) <= 8) continue;
        (QLineF(c, QPointF(x, y)).length() <= discPx ? inside : outside)++;
      }
    qInfo("changed pixels: %d inside the burr's disc (r = %.1f px), %d outside", inside, discPx, outside);
    QVERIFY(inside > 0.5 * M_PI * burrPx * burrPx);
    QCOMPARE(outside, 0);
    FIVRS_COMPARE_BASELINE(after, "render_carved");
  }

  void carvingNeverUploadsTheWholeVolume() {
    // Bytes per update depend on the burr (in voxels), not on the volume: the same burr in a
    // volume of 8x the voxels uploads the same bytes.
    std::uint64_t bytesPerUpdate[2] = {};
    for (int v = 0; v < 2; ++v) {
      const int n = v == 0 ? 64 : 128;
      reset(n);
      grab();  // the one whole upload
      UploadStats start = r_->scene().uploader().stats();
      QCOMPARE(start.fullUploads, std::uint64_t(1));
      r_->scene().uploader().resetStats();
      const double voxel = 64.0 / n;
      std::uint64_t expected = 0;
      // Voxel centres sit at (m + 0.5) voxels from the origin here (even n): burr centres on them
      // give the same box in voxels at both sizes.
      auto onGrid = [voxel](double mm) { return (std::floor(mm / voxel) + 0.5) * voxel; };
      for (int step = 0; step < 6; ++step) {
        // A stroke through the wall with a 4-voxel burr radius.
        const Vec3 c{onGrid(-20.0 + 8.0 * step), onGrid(14.5), onGrid(0.0)};
        const VoxelBox box = test::carveSphere(*scene_, c, 4 * voxel);
        VoxelBox grown = box;
        for (int a = 0; a < 3; ++a) grown.lo[a] = std::max(0, box.lo[a] - 1), grown.hi[a] = std::min(n - 1, box.hi[a] + 1);
        expected += grown.voxelCount() * 4;
        r_->scene().updateVoxels(box);
        grab();
      }
      const UploadStats& st = r_->scene().uploader().stats();
      QCOMPARE(st.fullUploads, std::uint64_t(0));
      QCOMPARE(st.fallbacks, std::uint64_t(0));
      QCOMPARE(st.partialUploads, std::uint64_t(6));
      QCOMPARE(st.partialBytes, expected);
      bytesPerUpdate[v] = st.partialBytes / 6;
      QVERIFY(bytesPerUpdate[v] < std::uint64_t(n) * n * n * 4 / 20);
    }
    QCOMPARE(bytesPerUpdate[0], bytesPerUpdate[1]);
  }

  void fallbackDrawsTheSameAsPartialUploads() {
    auto a = test::makeRenderScene(64), b = test::makeRenderScene(64);
    OffscreenRenderer partial(kSize, kSize), fallback(kSize, kSize);
    partial.setDataset(a);
    fallback.setDataset(b);
    fallback.scene().uploader().setForceFallback(true);
    partial.grab();
    fallback.grab();
    partial.scene().uploader().resetStats();
    fallback.scene().uploader().resetStats();
    for (const Vec3& c : {Vec3{-4, -15, 4}, Vec3{10, 9, -5}, Vec3{-15, 9, 15}}) {
      partial.scene().updateVoxels(test::carveSphere(*a, c, 4.0));
      fallback.scene().updateVoxels(test::carveSphere(*b, c, 4.0));
      const QImage p = toQImage(partial.grab()), f = toQImage(fallback.grab());
      QVERIFY(meanDiff(p, f) < 0.01);
    }
    QCOMPARE(partial.scene().uploader().stats().fullUploads, std::uint64_t(0));
    QCOMPARE(partial.scene().uploader().stats().partialUploads, std::uint64_t(3));
    QCOMPARE(fallback.scene().uploader().stats().fallbacks, std::uint64_t(3));
    QCOMPARE(fallback.scene().uploader().stats().fullUploads, std::uint64_t(3));
    QCOMPARE(fallback.scene().uploader().stats().partialUploads, std::uint64_t(0));
    // Voxels changed behind the renderer's back stay invisible: proof the texture is not re-read.
    const QImage before = toQImage(partial.grab());
    std::fill(a->occupancy->bytes().begin(), a->occupancy->bytes().end(), uint8_t(0));
    QVERIFY(meanDiff(toQImage(partial.grab()), before) < 0.01);
  }

  void segmentEditsAreUniformsOnly() {
    reset();
    const QImage base = show(look(3, true));
    r_->scene().uploader().resetStats();
    Segment& ball = scene_->segmentation->segments()[1];
    ball.visible3D = false;
    r_->scene().updateSegmentAppearance();
    const QImage hidden = grab();
    keep(hidden, "ball_hidden");
    const QPoint ballPx = project(r_->renderer(), {-4, -17, 4}).toPoint();
    QVERIFY(qRed(hidden.pixel(ballPx)) < 2 * qGreen(hidden.pixel(ballPx)));  // the wall shows through
    // Its shadow went with it.
    const QPoint shadowPx = project(r_->renderer(), {6, 9, -6}).toPoint();
    QVERIFY(luma(hidden.pixel(shadowPx)) > luma(base.pixel(shadowPx)) + 25);
    ball.visible3D = true;
    ball.opacity = 0.45;
    r_->scene().updateSegmentAppearance();
    const QImage translucent = grab();
    keep(translucent, "ball_translucent");
    const QRgb t = translucent.pixel(ballPx), o = base.pixel(ballPx);
    QVERIFY(qRed(t) > qGreen(t));             // still reddish
    QVERIFY(maxChannelDiff(t, o) > 20);        // but not the opaque ball
    ball.opacity = 1.0;
    ball.color = {0.1, 0.3, 0.9};
    r_->scene().updateSegmentAppearance();
    const QRgb blue = grab().pixel(ballPx);
    QVERIFY(qBlue(blue) > 2 * qRed(blue));
    ball.color = {0.85, 0.20, 0.15};
    r_->scene().updateSegmentAppearance();
    QVERIFY(meanDiff(grab(), base) < 0.01);
    const UploadStats& st = r_->scene().uploader().stats();
    QCOMPARE(st.partialUploads + st.fullUploads + st.fallbacks, std::uint64_t(0));
  }

  void hidingTheWallRevealsWhatIsInside() {
    reset();
    // A sphere of "nerve" buried inside the wall, invisible while the wall is opaque.
    const ImageGeometry& g = scene_->geometry();
    uint8_t* lab = scene_->segmentation->layer(0).data<uint8_t>();
    for (int k = 0; k < g.dims[2]; ++k)
      for (int j = 0; j < g.dims[1]; ++j)
        for (int i = 0; i < g.dims[0]; ++i) {
          const Vec3 p = g.indexToPhysical({double(i), double(j), double(k)});
          if ((p[0] - 18) * (p[0] - 18) + (p[1] - 16) * (p[1] - 16) + (p[2] - 18) * (p[2] - 18) < 25)
            lab[g.linearIndex(i, j, k)] = 3;
        }
    r_->scene().updateVoxels(g.wholeBox());
    const QImage opaque = show(look(3, false));
    const QPoint buried = project(r_->renderer(), {18, 11, 18}).toPoint();
    QVERIFY(qBlue(opaque.pixel(buried)) > 150);  // the wall is ivory there
    scene_->segmentation->segments()[0].visible3D = false;
    r_->scene().updateSegmentAppearance();
    const QImage revealed = grab();
    keep(revealed, "wall_hidden");
    const QRgb c = revealed.pixel(buried);
    QVERIFY2(qRed(c) > 100 && qBlue(c) < qRed(c) / 2, "the yellow nerve should show where the wall was");
    scene_->segmentation->segments()[0].opacity = 0.3;
    scene_->segmentation->segments()[0].visible3D = true;
    r_->scene().updateSegmentAppearance();
    const QImage through = grab();
    keep(through, "wall_translucent");
    QVERIFY(maxChannelDiff(through.pixel(buried), opaque.pixel(buried)) > 20);
  }

  void cropBoxCutsTheVolume() {
    reset();
    const QImage full = show(look(3, false));
    RenderSettings s = look(3, false);
    s.cropEnabled = true;
    s.crop = {0.0, 0.5, 0.0, 1.0, 0.0, 1.0};  // keep patient right (i < 50 %)
    const QImage cropped = show(s);
    keep(cropped, "cropped");
    // Seen from anterior the patient's left (+x) is on the screen's right: it must be gone.
    const double cut = project(r_->renderer(), {0, 0, 0}).x();
    int rightOfCut = 0, leftChanged = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        if (x > cut + 3) rightOfCut += maxChannelDiff(cropped.pixel(x, y), background_.pixel(x, y)) > 8;
        if (x < cut - 40) leftChanged += maxChannelDiff(cropped.pixel(x, y), full.pixel(x, y)) > 8;
      }
    QCOMPARE(rightOfCut, 0);
    QCOMPARE(leftChanged, 0);
    // Cutting the ball's front away leaves a solid, flat-lit face (capped), not a hollow shell.
    s.crop = {0.0, 1.0, 0.45, 1.0, 0.0, 1.0};
    const QImage capped = show(s);
    keep(capped, "cropped_front");
    const QPoint ball = project(r_->renderer(), {-4, -17, 4}).toPoint();
    const QRgb c = capped.pixel(ball), off = capped.pixel(ball + QPoint(6, 6));
    QVERIFY2(qRed(c) > 120 && qRed(c) > 2 * qGreen(c), "the cut ball should show its red cap");
    QVERIFY(maxChannelDiff(c, off) <= 3);  // a plane facing the viewer: one shade
    QVERIFY(maxChannelDiff(full.pixel(ball), full.pixel(ball + QPoint(6, 6))) > 3);  // a sphere: not
  }

  void dvrPresetsAndTransferEdits() {
    reset();
    RenderSettings s = look(3, true);
    s.mode = RenderMode::Dvr;
    s.preset = "bone";
    const QImage bone = show(s);
    QCOMPARE(r_->scene().mode(), VolumeScene::Mode::Dvr);
    keep(bone, "dvr_bone");
    FIVRS_COMPARE_BASELINE(bone, "render_dvr_bone");
    r_->scene().uploader().resetStats();
    s.preset = "soft-tissue";
    const QImage soft = show(s);
    keep(soft, "dvr_soft");
    QVERIFY(meanDiff(bone, soft) > 1.0);
    // The nerve (40 HU) is soft tissue: invisible in the bone preset, visible in soft tissue.
    const QPoint nerve = project(r_->renderer(), {-20, 5.5, -12}).toPoint();
    QVERIFY(maxChannelDiff(soft.pixel(nerve), bone.pixel(nerve)) > 15);
    // An edited transfer function (bone drawn green) applies without re-uploading anything.
    s.transfer = {{-1024, 0, 0, 0, 0}, {500, 0.1, 0.8, 0.2, 0}, {600, 0.1, 0.8, 0.2, 1}, {3071, 0.1, 0.8, 0.2, 1}};
    const QImage green = show(s);
    const QPoint wall = project(r_->renderer(), {18, 9, 18}).toPoint();
    QVERIFY(qGreen(green.pixel(wall)) > 2 * qRed(green.pixel(wall)));
    QCOMPARE(r_->scene().uploader().stats().partialUploads + r_->scene().uploader().stats().fullUploads,
             std::uint64_t(0));
    // Drilled material disappears in DVR too (partial upload, occupancy channel).
    s.transfer.clear();
    s.preset = "bone";
    show(s);
    r_->scene().updateVoxels(test::carveSphere(*scene_, {18, 9, 18}, 5.0));
    const QImage drilled = grab();
    keep(drilled, "dvr_drilled");
    QVERIFY(maxChannelDiff(drilled.pixel(wall), bone.pixel(wall)) > 20);
    QCOMPARE(r_->scene().uploader().stats().fullUploads, std::uint64_t(0));
  }

  void labelsOverCtAndMatcap() {
    reset();
    RenderSettings s = look(3, true);
    s.mode = RenderMode::LabelsOverCt;
    s.preset = "soft-tissue";
    const QImage over = show(s);
    QCOMPARE(r_->scene().mode(), VolumeScene::Mode::LabelsOverCt);
    keep(over, "labels_over_ct");
    FIVRS_COMPARE_BASELINE(over, "render_labels_over_ct");
    s.mode = RenderMode::Labels;
    const QImage phong = show(s);
    QVERIFY(meanDiff(over, phong) > 1.0);
    s.lighting = Lighting::Matcap;
    const QImage matcap = show(s);
    keep(matcap, "matcap");
    QVERIFY(meanDiff(matcap, phong) > 1.0);
    FIVRS_COMPARE_BASELINE(matcap, "render_matcap");
  }

  void modesFallBackToWhatTheDataHas() {
    OffscreenRenderer r(64, 64);
    RenderSettings s;
    s.mode = RenderMode::Dvr;
    r.setSettings(s);
    r.setDataset(test::makeRenderScene(32, false));  // labels only: no CT to render
    QCOMPARE(r.scene().mode(), VolumeScene::Mode::Labels);
    QVERIFY(!r.scene().hasIntensity());
    s.mode = RenderMode::LabelsOverCt;
    r.setSettings(s);
    QCOMPARE(r.scene().mode(), VolumeScene::Mode::Labels);
    r.setDataset(test::makeRenderScene(32, true, false));  // CT only
    QCOMPARE(r.scene().mode(), VolumeScene::Mode::Dvr);
    s.mode = RenderMode::Labels;
    r.setSettings(s);
    QCOMPARE(r.scene().mode(), VolumeScene::Mode::Dvr);
    QVERIFY(!r.scene().hasLabels());
    r.grab();
    r.setDataset(nullptr);
    QCOMPARE(r.scene().mode(), VolumeScene::Mode::Empty);
    r.grab();
  }

  void toolShadowFallsOnTheAnatomy() {
    reset();
    const QImage plain = show(look(3, true));
    ToolShadow tool;
    tool.enabled = true;
    tool.tip = {14, 2, 6};  // hovering in front of the wall, right of the ball
    tool.axis = {-0.3, -0.8, 0.5};
    tool.burrRadius = 2.0;
    tool.shaftRadius = 1.0;
    tool.shaftLength = 50;
    r_->scene().setToolShadow(tool);
    const QImage shaded = grab();
    keep(shaded, "tool_shadow");
    int darker = 0, brighter = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        darker += luma(shaded.pixel(x, y)) + 20 < luma(plain.pixel(x, y));
        brighter += luma(shaded.pixel(x, y)) > luma(plain.pixel(x, y)) + 2;
      }
    qInfo("tool shadow: %d pixels darker", darker);
    QVERIFY(darker > 30);
    QCOMPARE(brighter, 0);
    r_->scene().setToolShadow({});
    QVERIFY(meanDiff(grab(), plain) < 0.01);
  }

  void segmentsOfEveryLayerAreDrawn() {
    // A segment in a second label layer (Slicer's overlapping segments): drawn in its colour,
    // hidden with its visibility like any other.
    reset(64);
    scene_->segmentation->addLayer();
    uint8_t* l1 = scene_->segmentation->layer(1).data<uint8_t>();
    const ImageGeometry& g = scene_->geometry();
    for (int k = 0; k < g.dims[2]; ++k)
      for (int j = 0; j < g.dims[1]; ++j)
        for (int i = 0; i < g.dims[0]; ++i) {
          const Vec3 p = g.indexToPhysical({double(i), double(j), double(k)});
          if (std::abs(p[0] - 14) < 5 && std::abs(p[1] - 2) < 5 && std::abs(p[2] - 14) < 5) l1[g.linearIndex(i, j, k)] = 1;
        }
    Segment cube;
    cube.id = "Segment_4", cube.name = "Cube", cube.layer = 1, cube.labelValue = 1, cube.color = {0.1, 0.8, 0.2};
    scene_->segmentation->segments().push_back(cube);
    r_->setDataset(scene_);
    const QImage shown = show(look(3, false));
    keep(shown, "layer1");
    const QPoint at = project(r_->renderer(), {14, -3, 14}).toPoint();
    QVERIFY2(qGreen(shown.pixel(at)) > qRed(shown.pixel(at)) + 40, "the layer-1 cube should be green where it projects");
    scene_->segmentation->segments().back().visible3D = false;
    r_->scene().updateSegmentAppearance();
    const QImage hidden = grab();
    QVERIFY(qGreen(hidden.pixel(at)) < qRed(hidden.pixel(at)) + 10);
    reset();
  }

  void oddGridsDoNotBreak() {
    // Anisotropic, tiny and rotated grids: no crash, something drawn.
    auto d = test::makeRenderScene(40);
    d->image->geometry().spacing = {1.6, 1.0, 2.5};
    d->image->geometry().direction = {0, -1, 0, 1, 0, 0, 0, 0, 1};
    OffscreenRenderer r(96, 96);
    r.setDataset(d);
    const QImage img = toQImage(r.grab());
    QVERIFY(test::compareImages(img, toQImage(r.grab())).meanAbsDiff < 0.01);  // reproducible
    QVERIFY(test::compareImages(img, img.copy(0, 0, 1, 1).scaled(img.size()), 30).fractionDiffering > 0.05);
    auto tiny = test::makeRenderScene(2);
    r.setDataset(tiny);
    r.setSettings(look(5, true));
    r.grab();
    r.scene().updateVoxels({{-5, -5, -5}, {10, 10, 10}});
    r.grab();
  }

  void cleanupTestCase() { r_.reset(); }
};

QTEST_GUILESS_MAIN(TestVolumeRender)
#include "test_volume_render.moc"
