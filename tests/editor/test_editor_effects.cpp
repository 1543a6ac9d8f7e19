// Threshold, paint/erase, islands, logical operators and the --op spelling, on synthetic grids
// whose expected voxel sets follow from their construction.
#include <QtTest>

#include <cmath>
#include <stdexcept>

#include "EditorFixtures.h"
#include "editor/BrushEffect.h"
#include "editor/EffectSpec.h"
#include "editor/IslandsEffect.h"
#include "editor/LogicalEffect.h"
#include "editor/ThresholdEffect.h"

using namespace editortest;
using namespace fivrs::editor;

class TestEditorEffects : public QObject {
  Q_OBJECT
 private slots:
  void thresholdCountsEveryTypeInclusive();
  void thresholdPresetsAndRefusals();
  void paintSphereMatchesItsVolumeOnAnyGrid();
  void eraseRemovesTheSphereAndATinyBrushHitsOneVoxel();
  void islandsKeepLargestAndMinimumSize();
  void islandsSplitLargestFirst();
  void logicalOperators();
  void specsParseAndRefuse();
};

void TestEditorEffects::thresholdCountsEveryTypeInclusive() {
  // Each slice k has the value 100 k - 1000 ("HU"): the count is a whole number of slices.
  const ImageGeometry g = grid({20, 10, 50}, {0.5, 0.5, 1.0});
  Volume ct(g, ScalarType::Int16);
  for (int k = 0; k < 50; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 20; ++i) ct.data<int16_t>()[g.linearIndex(i, j, k)] = static_cast<int16_t>(100 * k - 1000);
  const BinaryMask empty(g);
  auto slicesIn = [](double lo, double hi) {
    int n = 0;
    for (int k = 0; k < 50; ++k) n += (100 * k - 1000 >= lo && 100 * k - 1000 <= hi) ? 1 : 0;
    return n;
  };
  for (auto [lo, hi] : {std::pair{226.0, 3071.0}, {-1000.0, -1000.0}, {300.0, 300.0}, {-50.0, 50.0}, {5000.0, 6000.0}}) {
    const EffectResult r = ThresholdEffect(lo, hi).apply({empty, &ct, nullptr}, {});
    QCOMPARE(r.segment.count(), std::size_t(slicesIn(lo, hi)) * 200);
    for (int k = 0; k < 50; ++k) QCOMPARE(r.segment.at(3, 4, k), 100 * k - 1000 >= lo && 100 * k - 1000 <= hi);
  }
  // Float voxels: bounds are inclusive to the value.
  Volume f(g, ScalarType::Float32);
  for (std::size_t n = 0; n < g.voxelCount(); ++n) f.data<float>()[n] = static_cast<float>(n % 7) * 0.5f;
  const EffectResult r = ThresholdEffect(1.0, 2.0).apply({empty, &f, nullptr}, {});
  std::size_t expected = 0;
  for (std::size_t n = 0; n < g.voxelCount(); ++n) expected += (n % 7 >= 2 && n % 7 <= 4) ? 1 : 0;
  QCOMPARE(r.segment.count(), expected);
  // Threshold replaces the segment: what was set outside the range goes.
  const BinaryMask full = block(g, {0, 0, 0}, {19, 9, 49});
  QCOMPARE(ThresholdEffect(-1000, -1000).apply({full, &ct, nullptr}, {}).segment.count(), std::size_t(200));
}

void TestEditorEffects::thresholdPresetsAndRefusals() {
  const ThresholdPreset* bone = findThresholdPreset("bone");
  QVERIFY(bone);
  QCOMPARE(bone->low, 226.0);
  QCOMPARE(bone->high, 3071.0);
  QVERIFY(findThresholdPreset("cortical-bone") && findThresholdPreset("cancellous-bone"));
  QVERIFY(!findThresholdPreset("liver"));
  // Cancellous and cortical ranges meet without overlapping, both inside "bone" or above it.
  QVERIFY(findThresholdPreset("cancellous-bone")->high < findThresholdPreset("cortical-bone")->low);
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ThresholdEffect(10, 5));
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ThresholdEffect(NAN, 5));
  const BinaryMask m(grid({4, 4, 4}, {1, 1, 1}));
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ThresholdEffect(0, 1).apply({m, nullptr, nullptr}, {}));
}

// Every voxel whose centre lies within d/2 of p is set, and no other (the brute-force set).
static void checkSphere(const BinaryMask& m, const Vec3& p, double d) {
  const ImageGeometry& g = m.geometry();
  std::size_t expected = 0;
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const Vec3 x = g.indexToPhysical({double(i), double(j), double(k)});
        const double r = std::sqrt(std::pow(x[0] - p[0], 2) + std::pow(x[1] - p[1], 2) + std::pow(x[2] - p[2], 2));
        QCOMPARE(m.at(i, j, k), r <= d / 2);
        expected += r <= d / 2 ? 1 : 0;
      }
  QCOMPARE(m.count(), expected);
}

void TestEditorEffects::paintSphereMatchesItsVolumeOnAnyGrid() {
  const double d = 10, ideal = 4.0 / 3.0 * M_PI * std::pow(d / 2, 3);  // 523.6 mm3
  ImageGeometry oblique = grid({70, 70, 40}, {0.35, 0.35, 0.6}, {-5, 3, 10});
  const double c = std::cos(0.5), s = std::sin(0.5);
  oblique.direction = {c, -s, 0, s, c, 0, 0, 0, 1};  // 28.6 degrees about S: not axis-aligned
  for (const ImageGeometry& g : {grid({50, 50, 50}, {0.5, 0.5, 0.5}), grid({60, 60, 20}, {0.4, 0.4, 1.2}, {10, -4, 2}), oblique}) {
    const Vec3 p = g.indexToPhysical({g.dims[0] / 2.0 + 0.3, g.dims[1] / 2.0 - 0.2, g.dims[2] / 2.0 + 0.1});
    const BinaryMask empty(g);
    const EffectResult r = BrushEffect(BrushMode::Paint, {p}, d).apply({empty, nullptr, nullptr}, {});
    checkSphere(r.segment, p, d);
    QVERIFY2(std::fabs(r.segment.volumeMm3() - ideal) / ideal < 0.03, qPrintable(QString::number(r.segment.volumeMm3())));
    QVERIFY(r.segment == sphereMask(g, p, d));
  }
}

void TestEditorEffects::eraseRemovesTheSphereAndATinyBrushHitsOneVoxel() {
  const ImageGeometry g = grid({40, 40, 40}, {0.5, 0.5, 0.5});
  const Vec3 p = g.indexToPhysical({20, 20, 20});
  const BinaryMask big = sphereMask(g, p, 12);
  const BinaryMask small = sphereMask(g, p, 6);
  const EffectResult r = BrushEffect(BrushMode::Erase, {p}, 6).apply({big, nullptr, nullptr}, {});
  QCOMPARE(r.segment.count(), big.count() - small.count());
  for (std::size_t n = 0; n < r.segment.size(); ++n) QCOMPARE(r.segment.at(n), big.at(n) && !small.at(n));
  // A stroke of two points paints both spheres.
  const Vec3 q = g.indexToPhysical({8, 8, 8});
  const EffectResult two = BrushEffect(BrushMode::Paint, {p, q}, 4).apply({BinaryMask(g), nullptr, nullptr}, {});
  QVERIFY(two.segment == unite(sphereMask(g, p, 4), sphereMask(g, q, 4)));
  // A brush smaller than a voxel, between voxel centres, still paints the nearest voxel.
  const Vec3 off = g.indexToPhysical({5.4, 6.2, 7.1});
  const EffectResult one = BrushEffect(BrushMode::Paint, {off}, 0.1).apply({BinaryMask(g), nullptr, nullptr}, {});
  QCOMPARE(one.segment.count(), std::size_t(1));
  QVERIFY(one.segment.at(5, 6, 7));
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, BrushEffect(BrushMode::Paint, {p}, 0));
}

// Islands of 27, 8, 1 and 1 voxels; the two singles touch each other only at a corner, and the
// 8-block touches the 27-block only along an edge: all are separate under face connectivity.
static BinaryMask islands(const ImageGeometry& g) {
  BinaryMask m = unite(block(g, {2, 2, 2}, {4, 4, 4}), block(g, {5, 5, 2}, {6, 6, 3}));
  m.set(12, 12, 12, true);
  m.set(13, 13, 13, true);
  return m;
}

void TestEditorEffects::islandsKeepLargestAndMinimumSize() {
  const ImageGeometry g = grid({16, 16, 16}, {0.5, 0.5, 0.5});  // 0.125 mm3 voxels
  const BinaryMask m = islands(g);
  QCOMPARE(m.count(), std::size_t(27 + 8 + 2));
  const EffectResult largest = IslandsEffect(IslandsMode::KeepLargest).apply({m, nullptr, nullptr}, {});
  QVERIFY(largest.segment == block(g, {2, 2, 2}, {4, 4, 4}));
  // 8 voxels are exactly 1 mm3: kept at 1 mm3, dropped just above.
  const EffectResult atOne = IslandsEffect(IslandsMode::RemoveSmaller, 1.0).apply({m, nullptr, nullptr}, {});
  QVERIFY(atOne.segment == unite(block(g, {2, 2, 2}, {4, 4, 4}), block(g, {5, 5, 2}, {6, 6, 3})));
  const EffectResult aboveOne = IslandsEffect(IslandsMode::RemoveSmaller, 1.01).apply({m, nullptr, nullptr}, {});
  QVERIFY(aboveOne.segment == largest.segment);
  const EffectResult none = IslandsEffect(IslandsMode::RemoveSmaller, 0.1).apply({m, nullptr, nullptr}, {});
  QVERIFY(none.segment == m);
  QVERIFY(IslandsEffect(IslandsMode::KeepLargest).apply({BinaryMask(g), nullptr, nullptr}, {}).segment.count() == 0);
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, IslandsEffect(IslandsMode::RemoveSmaller, -1));
}

void TestEditorEffects::islandsSplitLargestFirst() {
  const ImageGeometry g = grid({16, 16, 16}, {0.5, 0.5, 0.5});
  const BinaryMask m = islands(g);
  const EffectResult all = IslandsEffect(IslandsMode::Split, 0).apply({m, nullptr, nullptr}, {});
  QVERIFY(all.segment == block(g, {2, 2, 2}, {4, 4, 4}));
  QCOMPARE(all.newSegments.size(), std::size_t(3));
  QVERIFY(all.newSegments[0] == block(g, {5, 5, 2}, {6, 6, 3}));
  QCOMPARE(all.newSegments[1].count(), std::size_t(1));
  QCOMPARE(all.newSegments[2].count(), std::size_t(1));
  QVERIFY(all.newSegments[1] != all.newSegments[2]);
  const EffectResult big = IslandsEffect(IslandsMode::Split, 0.5).apply({m, nullptr, nullptr}, {});
  QCOMPARE(big.newSegments.size(), std::size_t(1));
}

void TestEditorEffects::logicalOperators() {
  const ImageGeometry g = grid({12, 12, 12}, {1, 1, 1});
  const BinaryMask a = block(g, {0, 0, 0}, {5, 5, 5});  // 216
  const BinaryMask b = block(g, {4, 4, 4}, {9, 9, 9});  // 216, overlap 2x2x2 = 8
  auto run = [&](LogicalOperation op) { return LogicalEffect(op, "b").apply({a, nullptr, &b}, {}).segment; };
  QCOMPARE(run(LogicalOperation::Add).count(), std::size_t(216 + 216 - 8));
  QVERIFY(run(LogicalOperation::Add) == unite(a, b));
  QCOMPARE(run(LogicalOperation::Subtract).count(), std::size_t(216 - 8));
  QVERIFY(!run(LogicalOperation::Subtract).at(4, 4, 4) && run(LogicalOperation::Subtract).at(3, 4, 4));
  QVERIFY(run(LogicalOperation::Intersect) == block(g, {4, 4, 4}, {5, 5, 5}));
  QVERIFY(run(LogicalOperation::Copy) == b);
  QCOMPARE(LogicalEffect(LogicalOperation::Add, "b").otherSegmentName(), std::string("b"));
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, LogicalEffect(LogicalOperation::Add, "b").apply({a, nullptr, nullptr}, {}));
}

void TestEditorEffects::specsParseAndRefuse() {
  std::string error;
  const std::pair<const char*, const char*> good[] = {
      {"threshold:226:3071", "threshold 226..3071"}, {"threshold:-1000.5:-3e2", "threshold -1000.5..-300"},
      {"islands:keep-largest", "keep largest island"}, {"islands:min-mm3:100", "remove islands under 100 mm3"},
      {"margin:1.5", "grow 1.5 mm"}, {"margin:-2", "shrink 2 mm"}, {"smooth:median:3", "median 3 mm"},
      {"smooth:opening:2", "opening 2 mm"}, {"smooth:closing:4", "closing 4 mm"},
      {"logical:add:bone", "add bone"}, {"logical:subtract:a:b", "subtract a:b"},
      {"logical:intersect:x y", "intersect with x y"}, {"fill-between-slices", "fill between slices"}};
  for (const auto& [spec, described] : good) {
    const auto e = parseEffectSpec(spec, &error);
    QVERIFY2(e, (std::string(spec) + ": " + error).c_str());
    QCOMPARE(e->describe(), std::string(described));
  }
  QCOMPARE(parseEffectSpec("logical:subtract:a:b", &error)->otherSegmentName(), std::string("a:b"));
  QVERIFY(parseEffectSpec("threshold:1:2", &error)->needsIntensity());
  const char* bad[] = {"", "blur:3", "threshold:1", "threshold:a:2", "threshold:5:1", "threshold:1:2:3",
                       "threshold:1e:2", "islands", "islands:min-mm3", "islands:min-mm3:-5", "islands:biggest",
                       "margin", "margin:0", "margin:1mm", "margin:nan", "smooth:gaussian:3", "smooth:median",
                       "smooth:median:0", "logical:xor:a", "logical:add:", "logical:copy", "fill-between-slices:2"};
  for (const char* spec : bad) {
    error.clear();
    QVERIFY2(!parseEffectSpec(spec, &error), spec);
    QVERIFY2(error.find(std::string("'") + spec + "'") != std::string::npos, error.c_str());
    QVERIFY2(error.find("accepted:") != std::string::npos, error.c_str());
  }
}

QTEST_APPLESS_MAIN(TestEditorEffects)
#include "test_editor_effects.moc"
