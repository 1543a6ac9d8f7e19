// The CPU side of the 3D renderer, without OpenGL: what SurfaceFieldBuilder packs into the volume
// texture (and that box updates equal a full repack), the settings' JSON round trip and the CT
// transfer-function presets.
#include <QTest>

#include <cmath>
#include <random>

#include "support/RenderTestScene.h"
#include "support/SyntheticDataset.h"
#include "render/CtPresets.h"
#include "render/RenderSettings.h"
#include "render/SurfaceFieldBuilder.h"

using namespace fivrs;
using Builder = SurfaceFieldBuilder;

namespace {

Builder::Options labelOptions(const Dataset& d, int n) {
  Builder::Options o;
  o.smoothingN = n;
  o.labelInField = Builder::segmentLabels(d);
  return o;
}

// The blurred channel by brute force: the N-point average on each axis (FIVRS's N^3 offsets),
// with linear interpolation at the half-voxel offsets of even N, clamped at the volume's edges.
double bruteSmoothed(const Builder& b, int i, int j, int k, int n) {
  const Index3 dims = b.dims();
  auto field = [&](int x, int y, int z) {
    return double(b.at(std::clamp(x, 0, dims[0] - 1), std::clamp(y, 0, dims[1] - 1),
                       std::clamp(z, 0, dims[2] - 1), Builder::kField));
  };
  // Per-axis sample positions and weights: odd N at integer offsets, even N at half offsets,
  // each half offset being the mean of its two neighbours.
  std::vector<std::pair<int, double>> taps;
  for (int s = 0; s < n; ++s) {
    const double o = s - 0.5 * (n - 1);
    if (n % 2) taps.push_back({int(o), 1.0 / n});
    else taps.push_back({int(std::floor(o)), 0.5 / n}), taps.push_back({int(std::ceil(o)), 0.5 / n});
  }
  double sum = 0;
  for (auto [dz, wz] : taps)
    for (auto [dy, wy] : taps)
      for (auto [dx, wx] : taps) sum += wx * wy * wz * field(i + dx, j + dy, k + dz);
  return sum;
}

}  // namespace

class TestSurfaceField : public QObject {
  Q_OBJECT
 private slots:
  void everyLabelLayerIsPacked() {
    // Segments in a second layer (Slicer's overlapping segments): their own render indices, the
    // higher layer's segment where two overlap; layer 1 reuses label value 1 for another segment.
    auto d = test::makeBoxesDataset();
    d->segmentation->addLayer();
    uint8_t* l1 = d->segmentation->layer(1).data<uint8_t>();
    const ImageGeometry& g = d->geometry();
    for (int k = 2; k < 8; ++k)
      for (int j = 2; j < 8; ++j)
        for (int i = 5; i < 11; ++i) l1[g.linearIndex(i, j, k)] = 1;  // overlaps Bone for i = 5..7
    l1[g.linearIndex(18, 1, 1)] = 2;
    Segment tumour, vessel;
    tumour.id = "Segment_3", tumour.name = "Tumour", tumour.layer = 1, tumour.labelValue = 1;
    vessel.id = "Segment_4", vessel.name = "Vessel", vessel.layer = 1, vessel.labelValue = 2;
    d->segmentation->segments().push_back(tumour);
    d->segmentation->segments().push_back(vessel);
    Builder b;
    b.build(d, labelOptions(*d, 0));
    QCOMPARE(int(b.at(3, 3, 3, Builder::kLabel)), 1);   // Bone only
    QCOMPARE(int(b.at(6, 3, 3, Builder::kLabel)), 3);   // Bone and Tumour: the higher layer
    QCOMPARE(int(b.at(9, 3, 3, Builder::kLabel)), 3);   // Tumour only
    QCOMPARE(int(b.at(13, 11, 4, Builder::kLabel)), 2); // Facial nerve (layer 0, label 2)
    QCOMPARE(int(b.at(18, 1, 1, Builder::kLabel)), 4);  // Vessel (layer 1, label 2)
    for (const auto& [i, j, k] : {std::array<int, 3>{3, 3, 3}, {6, 3, 3}, {9, 3, 3}, {18, 1, 1}})
      QCOMPARE(int(b.at(i, j, k, Builder::kField)), 255);
    QCOMPARE(int(b.at(11, 3, 3, Builder::kField)), 0);
  }

  void packsFieldLabelsAndIntensity() {
    auto d = test::makeBoxesDataset();
    // Label 7 has no segment: it must not form a surface (the shader would have no colour).
    d->segmentation->layer(0).data<uint8_t>()[d->geometry().linearIndex(0, 0, 0)] = 7;
    d->occupancy = std::make_shared<Volume>(d->geometry(), ScalarType::UInt8);
    std::fill(d->occupancy->bytes().begin(), d->occupancy->bytes().end(), uint8_t(255));
    d->occupancy->data<uint8_t>()[d->geometry().linearIndex(3, 3, 3)] = 100;  // partly drilled
    Builder b;
    b.build(d, labelOptions(*d, 0));
    QCOMPARE(b.dims(), d->geometry().dims);
    QCOMPARE(b.data().size(), d->geometry().voxelCount() * 4);
    QCOMPARE(int(b.at(3, 3, 3, Builder::kField)), 100);  // occupancy x inside a segment
    QCOMPARE(int(b.at(4, 4, 4, Builder::kField)), 255);
    QCOMPARE(int(b.at(4, 4, 4, Builder::kLabel)), 1);
    QCOMPARE(int(b.at(13, 11, 4, Builder::kLabel)), 2);
    QCOMPARE(int(b.at(0, 0, 0, Builder::kField)), 0);   // unnamed label
    QCOMPARE(int(b.at(0, 0, 0, Builder::kLabel)), 0);   // no segment: nothing to draw
    QCOMPARE(int(b.at(10, 0, 0, Builder::kField)), 0);  // background
    QCOMPARE(int(b.at(3, 3, 3, Builder::kSmoothed)), 100);  // N = 0: a copy of the field
    // The CT (value 10 i + j) packed linearly over its range.
    QVERIFY(b.hasIntensity());
    QCOMPARE(b.intensityLo(), 0.0);
    QCOMPARE(b.intensityHi(), 10.0 * 19 + 15);
    QCOMPARE(int(b.at(0, 0, 0, Builder::kIntensity)), 0);
    QCOMPARE(int(b.at(19, 15, 0, Builder::kIntensity)), 255);
    QCOMPARE(int(b.at(10, 5, 2, Builder::kIntensity)), int(std::lround(105 * 255.0 / 205)));

    // DVR packs occupancy alone, wherever the labels are.
    Builder::Options o = labelOptions(*d, 0);
    o.source = Builder::FieldSource::Occupancy;
    QCOMPARE(b.setOptions(o), b.wholeBox());
    QCOMPARE(int(b.at(10, 0, 0, Builder::kField)), 255);
    QCOMPARE(int(b.at(3, 3, 3, Builder::kField)), 100);
    QVERIFY(b.setOptions(o).empty());  // no change, nothing to upload
  }

  void ctIsPackedOverItsHuWindow() {
    auto d = test::makeRenderScene(16);  // CT from -1000 to 1400 HU
    d->image->data<int16_t>()[0] = -3000;  // outside the scanner's range: clamped, not stretched
    Builder b;
    b.build(d, labelOptions(*d, 0));
    QCOMPARE(b.intensityLo(), -1024.0);
    QCOMPARE(b.intensityHi(), 1400.0);
    QCOMPARE(int(b.at(0, 0, 0, Builder::kIntensity)), 0);
  }

  void labelOnlyFilesHaveNoIntensity() {
    auto adfLike = test::makeRenderScene(16, false);  // SEG modality, image = labels
    QVERIFY(!Builder::hasIntensityImage(*adfLike));
    auto copy = test::makeRenderScene(16, false);
    copy->modality = "OT";  // a label map that doubles as the image, whatever it is called
    QVERIFY(!Builder::hasIntensityImage(*copy));
    QVERIFY(Builder::hasIntensityImage(*test::makeRenderScene(16)));
    Builder b;
    b.build(adfLike, labelOptions(*adfLike, 0));
    QVERIFY(!b.hasIntensity());
    QCOMPARE(int(b.at(8, 8, 8, Builder::kIntensity)), 0);
  }

  void smoothedIsTheN3Average_data() {
    QTest::addColumn<int>("n");
    for (int n = 1; n <= 5; ++n) QTest::newRow(qPrintable(QString("N=%1").arg(n))) << n;
  }
  void smoothedIsTheN3Average() {
    QFETCH(int, n);
    auto d = test::makeRenderScene(24);
    Builder b;
    b.build(d, labelOptions(*d, n));
    QCOMPARE(Builder::smoothingRadius(n), n / 2);
    int worst = 0;
    for (int k = 0; k < 24; k += 3)
      for (int j = 0; j < 24; ++j)
        for (int i = 0; i < 24; i += 2)
          worst = std::max(worst, std::abs(int(b.at(i, j, k, Builder::kSmoothed)) -
                                           int(std::lround(bruteSmoothed(b, i, j, k, n)))));
    QVERIFY2(worst <= 1, qPrintable(QString("off by %1").arg(worst)));  // rounding only
  }

  void boxUpdatesEqualAFullRepack() {
    auto d = test::makeRenderScene(40);
    Builder incremental;
    incremental.build(d, labelOptions(*d, 3));
    std::mt19937 rng(7);
    VoxelBox all;
    for (int cut = 0; cut < 6; ++cut) {
      const Vec3 c{double(rng() % 40) - 20.0, double(rng() % 40) - 20.0, double(rng() % 40) - 20.0};
      const VoxelBox box = test::carveSphere(*d, c, 4.0);
      const VoxelBox out = incremental.update(box);
      // The changed texels: the box grown by the blur radius, clamped to the grid.
      for (int a = 0; a < 3; ++a) {
        QCOMPARE(out.lo[a], std::max(0, box.lo[a] - 1));
        QCOMPARE(out.hi[a], std::min(39, box.hi[a] + 1));
      }
      all.merge(out);
    }
    Builder full;
    full.build(d, labelOptions(*d, 3));
    QVERIFY(incremental.data() == full.data());
    QVERIFY(!all.empty());
    // An update outside the grid is clamped to nothing; empty boxes change nothing.
    QVERIFY(incremental.update({{50, 50, 50}, {60, 60, 60}}).empty());
    QVERIFY(incremental.update(VoxelBox{}).empty());
  }

  void emptyAndNullAreSafe() {
    Builder b;
    b.build(nullptr, {});
    QVERIFY(b.empty());
    QVERIFY(b.update({{0, 0, 0}, {3, 3, 3}}).empty());
    QVERIFY(b.setOptions(Builder::Options{}).empty());
    auto d = std::make_shared<Dataset>();
    d->image = std::make_shared<Volume>();
    b.build(d, {});
    QVERIFY(b.empty());
    // A one-voxel volume still blurs (clamped at every edge).
    auto one = test::makeRenderScene(1);
    b.build(one, labelOptions(*one, 5));
    QCOMPARE(b.data().size(), std::size_t(4));
  }

  void settingsRoundTrip() {
    RenderSettings s;
    s.mode = RenderMode::LabelsOverCt;
    s.preset = "soft-tissue";
    s.transfer = {{-100, 0.1, 0.2, 0.3, 0.0}, {300, 1, 0.9, 0.8, 0.7}};
    s.smoothingMethod = SmoothingMethod::Fivrs;
    s.smoothingN = 5;
    s.shadows = false;
    s.shadowSoftness = 0.25;
    s.lighting = Lighting::Matcap;
    s.sampleDistance = 0.125;
    s.background = Background::White;
    s.cropEnabled = true;
    s.crop = {0.1, 0.9, 0.2, 0.8, 0.0, 0.5};
    s.ctOverlayOpacity = 0.6;
    RenderSettings back;
    QVERIFY(fromJson(toJson(s), &back));
    QVERIFY(back == s);
    QVERIFY(back != RenderSettings{});
    // Unknown or missing fields keep what was there; garbage is refused and changes nothing.
    RenderSettings partial = s;
    QVERIFY(fromJson(R"({"smoothing_n": 2, "mode": "nonsense", "crop": [0, 1]})", &partial));
    QCOMPARE(partial.smoothingN, 2);
    QCOMPARE(partial.mode, RenderMode::LabelsOverCt);
    QCOMPARE(partial.crop, s.crop);
    RenderSettings untouched = s;
    QVERIFY(!fromJson("not json", &untouched));
    QVERIFY(untouched == s);
    QVERIFY(fromJson(R"({"smoothing_n": 99})", &untouched));
    QCOMPARE(untouched.smoothingN, kMaxSmoothingN);
    // The spellings the CLI accepts.
    RenderMode m;
    QVERIFY(parseRenderMode("dvr", &m) && m == RenderMode::Dvr);
    QVERIFY(!parseRenderMode("DVR ", &m));
    QCOMPARE(QString(toString(SmoothingMethod::Fast)), QString("fast"));
    QCOMPARE(RenderSettings{}.effectiveSmoothingN(), 3);
    RenderSettings off;
    off.smoothingN = 0;
    QCOMPARE(off.effectiveSmoothingN(), 0);
  }

  void presetsAndTransferTable() {
    QVERIFY(ctPresets().size() >= 4);
    for (const char* name : {"bone", "soft-tissue", "temporal-bone"}) QVERIFY(findCtPreset(name));
    QVERIFY(!findCtPreset("nope"));
    QVERIFY(ctPresetNames().find("temporal-bone") != std::string::npos);
    for (const CtPreset& p : ctPresets()) {
      QVERIFY(std::is_sorted(p.points.begin(), p.points.end(),
                             [](const TransferPoint& a, const TransferPoint& b) { return a.value < b.value; }));
      QCOMPARE(evaluateTransfer(p.points, -1024).opacity, 0.0);  // air is always transparent
      QVERIFY(evaluateTransfer(p.points, 2000).opacity > 0.5);     // dense bone always shows
    }
    const std::vector<TransferPoint> ramp{{0, 0, 0, 0, 0}, {100, 1, 0.5, 0, 1}};
    const TransferPoint mid = evaluateTransfer(ramp, 25);
    QCOMPARE(mid.opacity, 0.25);
    QCOMPARE(mid.g, 0.125);
    QCOMPARE(evaluateTransfer(ramp, -5).opacity, 0.0);
    QCOMPARE(evaluateTransfer(ramp, 500).opacity, 1.0);
    const TransferTable t = buildTransferTable(ramp, 0, 255);
    QCOMPARE(t[0][3], 0.0f);
    QCOMPARE(t[255][3], 1.0f);
    QVERIFY(std::abs(t[51][3] - 0.51f) < 1e-5);
    RenderSettings s;
    s.preset = "skin";
    QVERIFY(effectiveTransfer(s) == findCtPreset("skin")->points);
    s.transfer = ramp;
    QVERIFY(effectiveTransfer(s) == ramp);
    s.transfer.clear();
    s.preset = "unknown";
    QVERIFY(effectiveTransfer(s) == ctPresets().front().points);
  }
};

QTEST_GUILESS_MAIN(TestSurfaceField)
#include "test_surface_field.moc"
