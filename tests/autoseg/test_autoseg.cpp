// Multi-atlas segmentation on a synthetic temporal bone whose answers are known: a rigid motion
// plus a smooth deformation is undone (labels back within a voxel), a mirrored and permuted copy
// is found by the orientation search, and bad inputs are refused with a sentence.
#include <QtTest>

#include <cmath>

#include "AutosegFixtures.h"
#include "autoseg/AutoSegmenter.h"
#include "autoseg/OrientationSearch.h"
#include "autoseg/SyntheticIntensity.h"

using namespace autosegtest;
namespace as = fivrs::autoseg;

class TestAutoseg : public QObject {
  Q_OBJECT
 private slots:
  void recoversRigidMotionAndDeformation();
  void orientationSearchFindsMirroredPermutedCopy();
  void mirroredPermutedTargetIsSegmented();
  void refusesTwoDimensionalTarget();
  void refusesAtlasWithoutLabels();
  void refusesAtlasThatDoesNotOverlap();
  void refusesTargetWithoutContrast();
};

namespace {

constexpr int kN = 48;
const Vec3 kCentre{23.5, 23.5, 23.5};

// The 3x3 signed permutation that test maps target offsets to atlas offsets with.
const std::array<int, 9> kPermutation{0, 0, -1, 1, 0, 0, 0, 1, 0};

Vec3 permuted(const Vec3& p) {
  Vec3 out{};
  for (int r = 0; r < 3; ++r) {
    out[r] = kCentre[r];
    for (int c = 0; c < 3; ++c) out[r] += kPermutation[r * 3 + c] * (p[c] - kCentre[c]);
  }
  return out;
}

// 8 degrees about z, 5 about x, a 2.7 mm shift, and a sine deformation of up to 1.2 mm.
Vec3 deformed(const Vec3& p) {
  const double a = 8 * M_PI / 180, b = 5 * M_PI / 180;
  const Vec3 d{p[0] - kCentre[0], p[1] - kCentre[1], p[2] - kCentre[2]};
  const Vec3 rz{std::cos(a) * d[0] - std::sin(a) * d[1], std::sin(a) * d[0] + std::cos(a) * d[1], d[2]};
  const Vec3 r{rz[0], std::cos(b) * rz[1] - std::sin(b) * rz[2], std::sin(b) * rz[1] + std::cos(b) * rz[2]};
  const double w = 2 * M_PI / kN;
  return {kCentre[0] + r[0] + 2.0 + 1.2 * std::sin(w * p[1]), kCentre[1] + r[1] - 1.5 + 1.0 * std::sin(w * p[2]),
          kCentre[2] + r[2] + 1.0 + 0.8 * std::sin(w * p[0])};
}

as::Options logged() {
  as::Options o;
  o.log = [](const std::string& line) { qInfo("%s", line.c_str()); };
  return o;
}

as::Atlas atlasOf(std::shared_ptr<Segmentation> s, const char* name = "synthetic") { return {name, std::move(s)}; }

void expectError(const std::function<void()>& run, const char* phrase) {
  try {
    run();
    QFAIL("no error was raised");
  } catch (const as::AutosegError& e) {
    QVERIFY2(std::string(e.what()).find(phrase) != std::string::npos, e.what());
  }
}

}  // namespace

void TestAutoseg::recoversRigidMotionAndDeformation() {
  const auto atlas = anatomy(cube(kN));
  const auto truth = anatomy(cube(kN), deformed);
  const as::Result r = as::segmentWithAtlases(ctLike(*truth), {atlasOf(atlas)}, logged());
  const Volume& got = r.segmentation.layer(0);
  const Volume& want = truth->layer(0);
  for (uint8_t l : {kBone, kLabyrinth, kSinus, kEac}) {
    QVERIFY2(dice(got, want, l) >= 0.85, qPrintable(QString("label %1 Dice %2").arg(l).arg(dice(got, want, l))));
  }
  QVERIFY2(dice(got, want, kNerve) >= 0.7, qPrintable(QString("nerve Dice %1").arg(dice(got, want, kNerve))));
  // Before registration the small structures are far off (the motion moves them 3 to 5 mm).
  QVERIFY(dice(atlas->layer(0), want, kLabyrinth) < 0.6);
  for (uint8_t l : {kLabyrinth, kNerve, kSinus, kEac}) {
    const Vec3 a = centroid(got, l), b = centroid(want, l);
    const double mm = std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
    QVERIFY2(mm < 1.0, qPrintable(QString("label %1 centroid %2 mm off").arg(l).arg(mm)));
  }
  QCOMPARE(r.structures.size(), std::size_t(5));
  QCOMPARE(r.structures[1].name, std::string("Bony_Labyrinth"));
  QCOMPARE(r.structures[1].confidence, 1.0);  // one atlas: it always agrees with itself
  QVERIFY(!r.atlases.front().mirrored);
}

void TestAutoseg::orientationSearchFindsMirroredPermutedCopy() {
  const auto atlas = anatomy(cube(kN));
  const auto target = anatomy(cube(kN), permuted);
  const auto ranked = as::rankAxisOrientations(ctLike(*target), as::synthesizeIntensity(*atlas), 2.0);
  QCOMPARE(ranked.size(), std::size_t(48));
  as::AxisOrientation expected;
  expected.m = kPermutation;
  QVERIFY(expected.mirrored());
  QCOMPARE(ranked.front().orientation.describe(), expected.describe());
  QVERIFY(ranked.front().correlation > 0.9);
  QVERIFY2(ranked[1].correlation < ranked.front().correlation - 0.02,
           qPrintable(QString("runner-up %1 at %2, best %3").arg(ranked[1].orientation.describe().c_str())
                          .arg(ranked[1].correlation).arg(ranked.front().correlation)));  // not a near tie
}

void TestAutoseg::mirroredPermutedTargetIsSegmented() {
  const auto atlas = anatomy(cube(kN));
  const auto truth = anatomy(cube(kN), permuted);
  const as::Result r = as::segmentWithAtlases(ctLike(*truth), {atlasOf(atlas)}, logged());
  QVERIFY(r.atlases.front().mirrored);
  for (uint8_t l : {kBone, kLabyrinth, kNerve, kSinus, kEac}) {
    const double d = dice(r.segmentation.layer(0), truth->layer(0), l);
    QVERIFY2(d >= 0.85, qPrintable(QString("label %1 Dice %2").arg(l).arg(d)));
  }
}

void TestAutoseg::refusesTwoDimensionalTarget() {
  ImageGeometry g = cube(kN);
  g.dims[2] = 1;
  Volume slice(g, ScalarType::Int16);
  slice.data<int16_t>()[5] = 1000;
  expectError([&] { as::segmentWithAtlases(slice, {atlasOf(anatomy(cube(kN)))}); }, "3-D image");
}

void TestAutoseg::refusesAtlasWithoutLabels() {
  const Volume target = ctLike(*anatomy(cube(kN)));
  auto empty = std::make_shared<Segmentation>(cube(kN), 1);
  empty->segments() = anatomySegments();  // a table, but not one labelled voxel
  expectError([&] { as::segmentWithAtlases(target, {atlasOf(empty, "blank.seg.nrrd")}); }, "'blank.seg.nrrd' has segments but no labelled voxel");
  auto unnamed = std::make_shared<Segmentation>(cube(kN), 1);
  expectError([&] { as::segmentWithAtlases(target, {atlasOf(unnamed, "bare.seg.nrrd")}); }, "'bare.seg.nrrd' has no segments");
  expectError([&] { as::segmentWithAtlases(target, {}); }, "no atlas given");
}

void TestAutoseg::refusesAtlasThatDoesNotOverlap() {
  // The atlas 1 m away from the target, taken where its geometry puts it: nothing to register.
  const Volume target = ctLike(*anatomy(cube(kN)));
  auto far = anatomy(cube(kN, 1.0, {1000, 0, 0}), [](const Vec3& p) { return Vec3{p[0] - 1000, p[1], p[2]}; });
  as::Options options;
  options.searchOrientation = false;
  expectError([&] { as::segmentWithAtlases(target, {atlasOf(far, "far")}, options); }, "'far' does not overlap the target");
}

void TestAutoseg::refusesTargetWithoutContrast() {
  Volume flat(cube(kN), ScalarType::Int16);
  expectError([&] { as::segmentWithAtlases(flat, {atlasOf(anatomy(cube(kN)))}); }, "no contrast");
}

QTEST_GUILESS_MAIN(TestAutoseg)
#include "test_autoseg.moc"
