// Headset profiles (JSON, presets, error messages) and the CPU lens model the HMD pass mirrors.
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>

#include "render/HeadsetProfile.h"
#include "render/LensDistortion.h"

using namespace fivrs;

namespace {

std::string errorFor(const std::string& json) {
  HeadsetProfile p;
  std::string error;
  if (HeadsetProfile::fromJson(json, &p, &error, "headset profile 'x.json'")) return "(accepted)";
  return error;
}

bool contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

}  // namespace

class TestHeadsetProfile : public QObject {
  Q_OBJECT
 private slots:
  void presetsHoldTheFivrsVivePro() {
    HeadsetProfile p;
    QVERIFY(HeadsetProfile::preset("vive-pro", &p));
    QCOMPARE(p.eyeWidth, 1440);
    QCOMPARE(p.eyeHeight, 1600);
    QCOMPARE(p.k1, 0.098);
    QCOMPARE(p.k2, 0.324);
    QCOMPARE(p.k3, -0.241);
    QCOMPARE(p.scale, 0.89);
    QCOMPARE(p.lensSeparationMm, 57.863);
    QCOMPARE(p.ipdMm, 63.0);
    QVERIFY(p.model == DistortionModel::Fivrs);
    QVERIFY(p.validate().empty());
    HeadsetProfile g;
    QVERIFY(HeadsetProfile::preset("generic", &g));
    QVERIFY(g.validate().empty());
    QVERIFY(!HeadsetProfile::preset("oculus-dk0", &g));
    QCOMPARE(HeadsetProfile::presetNames().size(), std::size_t(2));
  }

  void jsonRoundTrip() {
    for (const std::string& name : HeadsetProfile::presetNames()) {
      HeadsetProfile p, back;
      QVERIFY(HeadsetProfile::preset(name, &p));
      std::string error;
      QVERIFY2(HeadsetProfile::fromJson(p.toJson(), &back, &error), error.c_str());
      QVERIFY(back == p);
    }
    // Every field survives, including ones no preset uses.
    HeadsetProfile odd;
    odd.name = "bench rig";
    odd.eyeWidth = 800, odd.eyeHeight = 600, odd.renderScale = 0.5, odd.ipdMm = 58.5;
    odd.convergenceMm = 350, odd.verticalFovDeg = 0, odd.lensVerticalMm = 20;
    odd.model = DistortionModel::Fivrs, odd.k1 = 0.01, odd.k2 = 0.02, odd.k3 = 0.0, odd.scale = 1.0;
    odd.chroma[0] = 0.99, odd.chroma[2] = 1.02;
    HeadsetProfile back;
    std::string error;
    QVERIFY2(HeadsetProfile::fromJson(odd.toJson(), &back, &error), error.c_str());
    QVERIFY(back == odd);
  }

  void exampleFilesMatchThePresets() {
    for (const std::string& name : HeadsetProfile::presetNames()) {
      const std::string path = std::string(FIVRS_RESOURCE_DIR) + "/headsets/" + name + ".json";
      HeadsetProfile fromFile, preset;
      std::string error;
      QVERIFY2(HeadsetProfile::fromJsonFile(path, &fromFile, &error), error.c_str());
      QVERIFY(HeadsetProfile::preset(name, &preset));
      QVERIFY2(fromFile == preset, path.c_str());
    }
    // load(): a preset name or a file.
    HeadsetProfile p;
    std::string error;
    QVERIFY(HeadsetProfile::load("vive-pro", &p, &error));
    QVERIFY(HeadsetProfile::load(std::string(FIVRS_RESOURCE_DIR) + "/headsets/generic.json", &p, &error));
    QCOMPARE(QString::fromStdString(p.name), QString("generic"));
  }

  void missingFieldsKeepDefaults() {
    HeadsetProfile p;
    std::string error;
    QVERIFY2(HeadsetProfile::fromJson(R"({"name": "mine", "ipd_mm": 60})", &p, &error), error.c_str());
    QCOMPARE(p.ipdMm, 60.0);
    QCOMPARE(p.eyeWidth, HeadsetProfile{}.eyeWidth);
    QCOMPARE(p.lensVertical(), 0.5 * p.screenHeightMm);
  }

  void errorsNameFileFieldAndFix() {
    // Which file, which field, what to do.
    const std::string wrongType = errorFor(R"({"ipd_mm": "63"})");
    QVERIFY2(contains(wrongType, "headset profile 'x.json'") && contains(wrongType, "'ipd_mm'") &&
                 contains(wrongType, "must be a number") && contains(wrongType, "vive-pro.json"),
             wrongType.c_str());
    const std::string unknown = errorFor(R"({"ipd": 63})");
    QVERIFY2(contains(unknown, "'ipd'") && contains(unknown, "ipd_mm"), unknown.c_str());
    const std::string nested = errorFor(R"({"distortion": {"k1": 0.1, "k4": 0.2}})");
    QVERIFY2(contains(nested, "'distortion.k4'"), nested.c_str());
    const std::string model = errorFor(R"({"distortion": {"model": "barrel"}})");
    QVERIFY2(contains(model, "'distortion.model'") && contains(model, "\"fivrs\""), model.c_str());
    const std::string pixels = errorFor(R"({"eye_width": 0})");
    QVERIFY2(contains(pixels, "'eye_width'") && contains(pixels, "1..16384"), pixels.c_str());
    const std::string range = errorFor(R"({"ipd_mm": 250})");
    QVERIFY2(contains(range, "'ipd_mm'") && contains(range, "0..100"), range.c_str());
    const std::string chroma = errorFor(R"({"chromatic_aberration": {"b": 1.5}})");
    QVERIFY2(contains(chroma, "'chromatic_aberration.b'"), chroma.c_str());
    const std::string fold = errorFor(R"({"distortion": {"model": "fivrs", "k1": -1.0, "k2": 0, "k3": 0, "scale": 1}})");
    QVERIFY2(contains(fold, "fold over"), fold.c_str());
    const std::string lens = errorFor(R"({"lens_vertical_mm": -3})");
    QVERIFY2(contains(lens, "'lens_vertical_mm'") && contains(lens, ">= 0"), lens.c_str());
    const std::string syntax = errorFor("{\"ipd_mm\": 63,");
    QVERIFY2(contains(syntax, "not valid JSON") && contains(syntax, "x.json"), syntax.c_str());
    QVERIFY(contains(errorFor("[1, 2]"), "JSON object"));

    HeadsetProfile p;
    std::string error;
    QVERIFY(!HeadsetProfile::fromJsonFile("/nonexistent/hmd.json", &p, &error));
    QVERIFY2(contains(error, "/nonexistent/hmd.json") && contains(error, "vive-pro"), error.c_str());
    QVERIFY(!HeadsetProfile::load("vive-pr0", &p, &error));
    QVERIFY2(contains(error, "vive-pr0"), error.c_str());
    // A failed parse leaves the profile as it was.
    HeadsetProfile before;
    HeadsetProfile::preset("vive-pro", &before);
    p = before;
    QVERIFY(!HeadsetProfile::fromJson(R"({"ipd_mm": -1})", &p, &error));
    QVERIFY(p == before);
  }

  void lensCentresFollowTheSeparation() {
    HeadsetProfile p;
    HeadsetProfile::preset("vive-pro", &p);
    const LensDistortion lens(p);
    // FIVRS: left lens at width - sep/2, right lens at sep/2, 1.774 mm nasal of each half's centre.
    QVERIFY(std::abs(lens.lensCenterMm(0)[0] - (61.411 - 57.863 / 2)) < 1e-9);
    QVERIFY(std::abs(lens.lensCenterMm(1)[0] - 57.863 / 2) < 1e-9);
    QVERIFY(std::abs(lens.lensCenterMm(0)[1] - 33.896) < 1e-9);
    QVERIFY(std::abs(lens.warpRadiusMm() - (61.411 - 57.863 / 2)) < 1e-9);
    // The two lens centres are lens_separation apart when the panels are put side by side.
    QVERIFY(std::abs((61.411 + lens.lensCenterMm(1)[0]) - lens.lensCenterMm(0)[0] - 57.863) < 1e-9);
  }

  void lensModelMatchesFivrsFormula() {
    HeadsetProfile p;
    HeadsetProfile::preset("vive-pro", &p);
    const LensDistortion lens(p);
    // r_src = r * (d + c|r| + b|r|^2 + a|r|^3) with FIVRS's HmdWarpParam (a, b, c, d).
    for (double rho : {0.0, 0.3, 0.7, 1.0}) {
      const double expected = 0.89 - 0.241 * rho + 0.324 * rho * rho + 0.098 * rho * rho * rho;
      QVERIFY(std::abs(lens.radialFactor(rho) - expected) < 1e-12);
    }
    // The lens centre maps to itself in every channel; the green source of a point halfway out
    // along x lies at radius rho * g(rho).
    const Vec2 c = lens.lensCenter(0);
    const Vec2 s = lens.sourceFor(c, 0, 0);
    QVERIFY(std::abs(s[0] - c[0]) < 1e-12 && std::abs(s[1] - c[1]) < 1e-12);
    const double R = lens.warpRadiusMm();
    const Vec2 half{c[0] + 0.5 * R / 61.411, c[1]};
    const Vec2 g = lens.sourceFor(half, 0, 1);
    QVERIFY(std::abs((g[0] - c[0]) * 61.411 / R - 0.5 * lens.radialFactor(0.5)) < 1e-12);
    // Red samples nearer the centre than green, blue farther (0.996 / 1.014).
    QVERIFY(lens.sourceFor(half, 0, 0)[0] < g[0] && lens.sourceFor(half, 0, 2)[0] > g[0]);
    // The polynomial model.
    HeadsetProfile poly;
    const LensDistortion even(poly);
    QVERIFY(std::abs(even.radialFactor(0.5) - 0.75 * (1 + 0.22 * 0.25 + 0.24 * 0.0625)) < 1e-12);
  }

  void inverseUndoesTheMapping() {
    for (const std::string& name : HeadsetProfile::presetNames()) {
      HeadsetProfile p;
      HeadsetProfile::preset(name, &p);
      const LensDistortion lens(p);
      for (int eye = 0; eye < 2; ++eye)
        for (int channel = 0; channel < 3; ++channel)
          for (double x : {0.1, 0.35, 0.5, 0.8, 0.95})
            for (double y : {0.05, 0.5, 0.9}) {
              const Vec2 src = lens.sourceFor({x, y}, eye, channel);
              const auto back = lens.panelFor(src, eye, channel);
              QVERIFY(back.has_value());
              QVERIFY(std::abs((*back)[0] - x) < 1e-9 && std::abs((*back)[1] - y) < 1e-9);
            }
      // Corners sample outside the eye image: they are black on the panel.
      const Vec2 corner = lens.sourceFor({0.0, 1.0}, 0, 1);
      QVERIFY2(corner[0] < 0 || corner[0] > 1 || corner[1] < 0 || corner[1] > 1, name.c_str());
    }
  }
};

QTEST_GUILESS_MAIN(TestHeadsetProfile)
#include "test_headset_profile.moc"
