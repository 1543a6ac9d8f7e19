// The lightmap lighting mode: its spherical-harmonics irradiance against a brute-force integral
// of the room's radiance, and in the renderer, light that stays with the patient: seen from above
// the anatomy is lit by the ceiling and lamp, seen from below by the dim floor, against Phong's
// camera-borne light in the same views.
#include <QTest>

#include <cmath>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "support/RenderTestScene.h"
#include "render/Lightmap.h"
#include "vtk_ext/OffscreenRenderer.h"

using namespace fivrs;

namespace {

// E(n) / pi by direct integration of radiance x max(cos, 0) over the sphere.
std::array<double, 3> bruteForce(const std::array<double, 3>& n) {
  std::array<double, 3> e{0, 0, 0};
  const int nt = 200, np = 400;
  for (int i = 0; i < nt; ++i) {
    const double theta = (i + 0.5) * M_PI / nt;
    const double w = std::sin(theta) * (M_PI / nt) * (2 * M_PI / np);
    for (int j = 0; j < np; ++j) {
      const double phi = (j + 0.5) * 2 * M_PI / np;
      const std::array<double, 3> d{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
      const double c = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
      if (c <= 0) continue;
      const auto r = Lightmap::radiance(d);
      for (int k = 0; k < 3; ++k) e[k] += r[k] * c * w / M_PI;
    }
  }
  return e;
}

double meanLuma(const RgbImage& img, const RgbImage& background) {
  double sum = 0;
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      int diff = 0;
      for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(img.at(x, y, c) - background.at(x, y, c)));
      if (diff < 20) continue;
      sum += 0.299 * img.at(x, y, 0) + 0.587 * img.at(x, y, 1) + 0.114 * img.at(x, y, 2);
      ++n;
    }
  return n ? sum / n : 0.0;
}

}  // namespace

class TestLightmap : public QObject {
  Q_OBJECT
 private slots:
  void shMatchesTheRoomsIrradiance() {
    // Order-2 SH keep the irradiance's low frequencies: a few percent off where the lamp is sharp.
    for (const std::array<double, 3> n : {std::array<double, 3>{0, 0, 1}, {0, 0, -1}, {0, -0.45, 0.89}, {1, 0, 0},
                                          {0, 0.7071, -0.7071}}) {
      const auto sh = Lightmap::irradiance(n), exact = bruteForce(n);
      for (int c = 0; c < 3; ++c)
        QVERIFY2(std::abs(sh[c] - exact[c]) < 0.08 * exact[c] + 0.01,
                 qPrintable(QString("n = (%1, %2, %3), channel %4: SH %5, integral %6")
                                .arg(n[0]).arg(n[1]).arg(n[2]).arg(c).arg(sh[c]).arg(exact[c])));
    }
    // Superior surfaces are lit far more than inferior ones.
    QVERIFY(Lightmap::irradiance({0, 0, 1})[1] > 2.5 * Lightmap::irradiance({0, 0, -1})[1]);
  }

  void theLightStaysWithThePatient() {
    std::string why;
    if (!OffscreenRenderer::displayAvailable(&why)) QFAIL(why.c_str());
    OffscreenRenderer r(192, 192);
    const RgbImage background = r.grab();
    r.setDataset(test::makeRenderScene(64));
    double ratio[2];
    for (int mode = 0; mode < 2; ++mode) {
      RenderSettings s;
      s.shadows = false;
      s.lighting = mode == 0 ? Lighting::Phong : Lighting::Lightmap;
      r.setSettings(s);
      double luma[2];
      for (int side = 0; side < 2; ++side) {
        r.scene().resetCamera(r.renderer());
        r.renderer()->GetActiveCamera()->Elevation(side == 0 ? 60 : -60);
        r.renderer()->GetActiveCamera()->OrthogonalizeViewUp();
        r.renderer()->ResetCameraClippingRange();
        luma[side] = meanLuma(r.grab(), background);
      }
      ratio[mode] = luma[0] / luma[1];
      qInfo("%s: seen from above %.1f, from below %.1f (ratio %.2f)", mode == 0 ? "Phong" : "lightmap", luma[0],
            luma[1], ratio[mode]);
    }
    // The same views and geometry under both: Phong's light comes with the camera, so its ratio is
    // the geometry's alone; the lightmap lifts the view from above (the ceiling side) against it.
    QVERIFY2(ratio[1] / ratio[0] > 1.3, qPrintable(QString("lightmap / Phong ratio %1").arg(ratio[1] / ratio[0])));
  }
};

QTEST_MAIN(TestLightmap)
#include "test_lightmap.moc"
