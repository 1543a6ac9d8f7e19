// The shadow map (vtk_ext/ShadowMapPass) under Xvfb + llvmpipe, on the render test scene (a ball
// in front of a wall, the key light at the upper left): a map is made exactly when the settings
// ask for one, its shadow falls where the ray-marched one does, PCF widens the penumbra with the
// softness, carving the ball lets light through, the drill casts its shadow through the map, and
// DVR is shadowed through the map too.
#include <QImage>
#include <QTest>

#include <cmath>

#include <vtkAssembly.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "ImageCompare.h"
#include "support/RenderTestScene.h"
#include "vtk_ext/DrillActor.h"
#include "vtk_ext/OffscreenRenderer.h"
#include "vtk_ext/ShadowMapPass.h"

using namespace fivrs;

namespace {

constexpr int kSize = 256;

std::vector<int> luma(const RgbImage& f) {
  std::vector<int> l(std::size_t(f.width) * f.height);
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x)
      l[std::size_t(y) * f.width + x] = (299 * f.at(x, y, 0) + 587 * f.at(x, y, 1) + 114 * f.at(x, y, 2)) / 1000;
  return l;
}

RenderSettings look(bool shadows, ShadowMethod method, double softness = 0.5) {
  RenderSettings s;
  s.shadows = shadows;
  s.shadowMethod = method;
  s.shadowSoftness = softness;
  return s;
}

// Pixels at least `by` darker than in `lit`.
std::vector<bool> darker(const std::vector<int>& lit, const std::vector<int>& shadowed, int by) {
  std::vector<bool> m(lit.size());
  for (std::size_t i = 0; i < lit.size(); ++i) m[i] = shadowed[i] + by <= lit[i];
  return m;
}

double iou(const std::vector<bool>& a, const std::vector<bool>& b) {
  int both = 0, either = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    both += a[i] && b[i];
    either += a[i] || b[i];
  }
  return either ? double(both) / either : 1.0;
}

int count(const std::vector<bool>& m) { return int(std::count(m.begin(), m.end(), true)); }

}  // namespace

class TestShadowMap : public QObject {
  Q_OBJECT
 private:
  std::unique_ptr<OffscreenRenderer> r_;
  std::shared_ptr<Dataset> scene_;

  ShadowMapPass* pass() { return static_cast<ShadowMapPass*>(r_->scene().shadowPass()); }
  // World point -> pixel (origin top-left).
  QPoint project(const Vec3& w) {
    vtkRenderer* ren = r_->renderer();
    ren->SetWorldPoint(w[0], w[1], w[2], 1.0);
    ren->WorldToDisplay();
    const double* d = ren->GetDisplayPoint();
    return {int(std::lround(d[0])), int(std::lround(kSize - 1 - d[1]))};
  }
  std::vector<int> show(const RenderSettings& s) {
    r_->setSettings(s);
    return luma(r_->grab());
  }
  void keepDiff(const char* name, const std::vector<int>& lit, const std::vector<int>& shadowed) {
    const QString dir = qEnvironmentVariable("FIVRS_TEST_ARTIFACTS");
    if (dir.isEmpty()) return;
    QImage d(kSize, kSize, QImage::Format_RGB32);
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const int v = std::clamp(4 * (lit[std::size_t(y) * kSize + x] - shadowed[std::size_t(y) * kSize + x]), 0, 255);
        d.setPixel(x, y, qRgb(v, v, v));
      }
    d.save(dir + "/shadow_" + name + ".png");
  }

 private slots:
  void initTestCase() {
    std::string why;
    if (!OffscreenRenderer::displayAvailable(&why)) QFAIL(why.c_str());
    r_ = std::make_unique<OffscreenRenderer>(kSize, kSize);
    scene_ = test::makeRenderScene(96);
    r_->setDataset(scene_);
  }

  void aMapIsMadeExactlyWhenAsked() {
    r_->setSettings(look(true, ShadowMethod::Map));
    const RgbImage frame = r_->grab();
    QImage img(frame.rgb.data(), frame.width, frame.height, 3 * frame.width, QImage::Format_RGB888);
    FIVRS_COMPARE_BASELINE(img.convertToFormat(QImage::Format_RGB32), "render_shadow_map");
    QCOMPARE(pass()->mapSize(), kSize / 2);  // half the renderer's side
    QCOMPARE(ShadowMapPass::mapSizeFor(4000, 3000), 1024);
    QCOMPARE(ShadowMapPass::mapSizeFor(100, 40), 40);
    QVERIFY(pass()->lightCamera()->GetParallelProjection());
    show(look(true, ShadowMethod::RayMarched));
    QCOMPARE(pass()->mapSize(), 0);
    show(look(false, ShadowMethod::Map));
    QCOMPARE(pass()->mapSize(), 0);
  }

  void theMapsShadowFallsWhereTheRayMarchedOneDoes() {
    const std::vector<int> lit = show(look(false, ShadowMethod::Map));
    const std::vector<int> map = show(look(true, ShadowMethod::Map));
    const std::vector<int> marched = show(look(true, ShadowMethod::RayMarched));
    keepDiff("map", lit, map);
    keepDiff("marched", lit, marched);
    const auto inMap = darker(lit, map, 25), inMarched = darker(lit, marched, 25);
    qInfo("shadowed pixels: map %d, ray-marched %d, overlap (IoU) %.2f", count(inMap), count(inMarched),
          iou(inMap, inMarched));
    QVERIFY(count(inMarched) > 800);  // the ball's shadow on the wall is large in this view
    QVERIFY(iou(inMap, inMarched) > 0.7);
    // Shadows only darken.
    for (std::size_t i = 0; i < lit.size(); ++i)
      if (map[i] > lit[i] + 2) QFAIL(qPrintable(QString("pixel %1 brighter with the shadow map").arg(i)));
  }

  void pcfWidensThePenumbraWithTheSoftness() {
    const std::vector<int> lit = show(look(false, ShadowMethod::Map));
    const auto penumbra = [&](double softness) {
      const std::vector<int> s = show(look(true, ShadowMethod::Map, softness));
      const auto any = darker(lit, s, 4), full = darker(lit, s, 40);
      return count(any) - count(full);
    };
    const int hard = penumbra(0.0), soft = penumbra(1.0);
    qInfo("penumbra pixels: softness 0 -> %d, softness 1 -> %d", hard, soft);
    QVERIFY(soft > hard + 50);
  }

  void carvingTheOccluderLetsLightThrough() {
    auto carved = test::makeRenderScene(96);
    r_->setDataset(carved);
    const std::vector<int> lit = show(look(false, ShadowMethod::Map));
    const std::vector<int> before = show(look(true, ShadowMethod::Map));
    // Remove the ball: its shadow must go (the map follows the volume's occupancy).
    r_->scene().updateVoxels(test::carveSphere(*carved, {-4, -6, 4}, 12.5));
    const std::vector<int> after = luma(r_->grab());
    const std::vector<int> marched = show(look(true, ShadowMethod::RayMarched));
    const std::vector<int> litAfter = show(look(false, ShadowMethod::Map));
    r_->setDataset(scene_);
    keepDiff("carved_map", litAfter, after);
    keepDiff("carved_marched", litAfter, marched);
    // A patch of wall in the ball's shadow (above the rod and its own shadow): dark before,
    // lit after. What stays shadowed is the rod's shadow (wider here than the ray-marched one:
    // the PCF penumbra).
    const QPoint p = project({6, 9, -6});
    double dropBefore = 0, dropAfter = 0;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const std::size_t i = std::size_t(p.y() + dy) * kSize + std::size_t(p.x() + dx);
        dropBefore += (lit[i] - before[i]) / 25.0;
        dropAfter += (litAfter[i] - after[i]) / 25.0;
      }
    const auto ballShadow = darker(lit, before, 25), shadowAfter = darker(litAfter, after, 25),
               marchedAfter = darker(litAfter, marched, 25);
    qInfo("wall patch darkened by %.1f before carving, %.1f after; shadowed pixels before %d, after %d "
          "(ray-marched after %d)", dropBefore, dropAfter, count(ballShadow), count(shadowAfter), count(marchedAfter));
    QVERIFY(dropBefore > 40);
    QVERIFY(std::abs(dropAfter) < 2);
    QVERIFY(count(shadowAfter) < count(ballShadow) / 2);
  }

  void theDrillCastsItsShadowThroughTheMap() {
    // The drill (an opaque actor in the renderer) in front of the wall, away from the ball.
    DrillActor drill;
    drill.setBurr(6.0, false);
    drill.setPose({12, -2, 14}, {0.2, -0.6, 0.77});
    drill.setVisible(true);
    const auto render = [&](const RenderSettings& s, bool withDrill) {
      if (withDrill) r_->renderer()->AddActor(drill.prop());
      const std::vector<int> l = show(s);
      if (withDrill) r_->renderer()->RemoveActor(drill.prop());
      return l;
    };
    const std::vector<int> plainOff = render(look(false, ShadowMethod::Map), false),
                           drillOff = render(look(false, ShadowMethod::Map), true);
    std::vector<bool> silhouette(plainOff.size());
    for (std::size_t i = 0; i < plainOff.size(); ++i) silhouette[i] = std::abs(plainOff[i] - drillOff[i]) > 2;
    const auto castShadow = [&](ShadowMethod m) {
      const std::vector<int> without = render(look(true, m), false), with = render(look(true, m), true);
      const auto d = darker(without, with, 25);
      int n = 0;
      for (std::size_t i = 0; i < d.size(); ++i) n += d[i] && !silhouette[i];
      return n;
    };
    const int map = castShadow(ShadowMethod::Map), marched = castShadow(ShadowMethod::RayMarched);
    if (const QString dir = qEnvironmentVariable("FIVRS_TEST_ARTIFACTS"); !dir.isEmpty()) {
      r_->renderer()->AddActor(drill.prop());
      r_->setSettings(look(true, ShadowMethod::Map));
      std::string error;
      r_->writePng((dir + "/shadow_drill.png").toStdString(), &error);
      r_->renderer()->RemoveActor(drill.prop());
    }
    qInfo("drill silhouette %d pixels; its shadow on the anatomy: map %d pixels, ray-marched without the analytic "
          "tool shadow %d", count(silhouette), map, marched);
    QVERIFY(count(silhouette) > 100);
    QVERIFY(map > 150);
    QVERIFY(marched < 10);  // the ray-marched method needs the analytic tool shadow for this
  }

  void dvrIsShadowedThroughTheMap() {
    RenderSettings lit = look(false, ShadowMethod::Map), map = look(true, ShadowMethod::Map),
                   marched = look(true, ShadowMethod::RayMarched);
    for (RenderSettings* s : {&lit, &map, &marched}) s->mode = RenderMode::Dvr;
    const std::vector<int> a = show(lit), b = show(map), c = show(marched);
    QCOMPARE(pass()->mapSize(), 0);  // the last render was the ray-marched one
    keepDiff("dvr_map", a, b);
    const auto inMap = darker(a, b, 25), inMarched = darker(a, c, 25);
    qInfo("DVR shadowed pixels: map %d, ray-marched %d, IoU %.2f", count(inMap), count(inMarched), iou(inMap, inMarched));
    QVERIFY(count(inMarched) > 500);
    QVERIFY(iou(inMap, inMarched) > 0.6);
  }
};

QTEST_MAIN(TestShadowMap)
#include "test_shadow_map.moc"
