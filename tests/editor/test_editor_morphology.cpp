// Margin, smoothing and fill between slices against shapes whose result is known in mm: balls of
// known radius (isotropic and anisotropic voxels), blocks with spikes, holes and gaps, circles
// a few slices apart.
#include <QtTest>

#include <cmath>

#include "EditorFixtures.h"
#include "editor/FillBetweenSlicesEffect.h"
#include "editor/MarginEffect.h"
#include "editor/SmoothingEffect.h"

using namespace editortest;
using namespace fivrs::editor;

class TestEditorMorphology : public QObject {
  Q_OBJECT
 private slots:
  void growBallByOneMm();
  void marginOnAnisotropicVoxels();
  void shrinkBall();
  void marginAtTheGridBorder();
  void smoothingRadiusFollowsSlicer();
  void medianRemovesSpikesAndFillsHoles();
  void openingAndClosing();
  void fillBetweenIdenticalCircles();
  void fillBetweenGrowingCircles();
  void fillAlongAnotherAxis();
};

namespace {

// The farthest set voxel from c along +/- each index axis, in mm.
Vec3 axisExtent(const BinaryMask& m, const Index3& c) {
  Vec3 out{};
  for (int a = 0; a < 3; ++a) {
    double far = 0;
    for (int dir : {-1, 1})
      for (int step = 0;; ++step) {
        Index3 p = c;
        p[a] += dir * step;
        if (!m.geometry().contains(p) || !m.at(p[0], p[1], p[2])) break;
        far = std::max(far, step * m.geometry().spacing[a]);
      }
    out[a] = far;
  }
  return out;
}

bool contains(const BinaryMask& big, const BinaryMask& small) {
  for (std::size_t n = 0; n < big.size(); ++n)
    if (small.at(n) && !big.at(n)) return false;
  return true;
}

// Radius of the ball with the mask's volume.
double equivalentRadius(const BinaryMask& m) { return std::cbrt(3 * m.volumeMm3() / (4 * M_PI)); }

}  // namespace

void TestEditorMorphology::growBallByOneMm() {
  const ImageGeometry g = grid({48, 48, 48}, {0.5, 0.5, 0.5});
  const Index3 c{24, 24, 24};
  const BinaryMask b5 = ball(g, c, 5);
  const EffectResult r = MarginEffect(1).apply({b5, nullptr, nullptr}, {});
  // Grown by 1 mm: every voxel within 1 mm of the ball and no other, so the result lies between
  // the balls of radius 6 - half a voxel and 6.
  QVERIFY(contains(ball(g, c, 6), r.segment));
  QVERIFY(contains(r.segment, ball(g, c, 6 - 0.25)));
  QVERIFY(std::fabs(equivalentRadius(r.segment) - equivalentRadius(ball(g, c, 6))) <= 0.25);
  QCOMPARE(axisExtent(r.segment, c), (Vec3{6, 6, 6}));
}

void TestEditorMorphology::marginOnAnisotropicVoxels() {
  // 0.4 x 0.4 x 1.0 mm voxels: the grown ball is round in mm, not in voxels.
  const ImageGeometry g = grid({50, 50, 24}, {0.4, 0.4, 1.0});
  const Index3 c{25, 25, 12};
  const BinaryMask b4 = ball(g, c, 4);
  const EffectResult r = MarginEffect(2).apply({b4, nullptr, nullptr}, {});
  QVERIFY(contains(ball(g, c, 6), r.segment));
  QVERIFY(contains(r.segment, ball(g, c, 6 - 0.5)));  // half the coarsest voxel
  const Vec3 ext = axisExtent(r.segment, c);
  QVERIFY(std::fabs(ext[0] - 6) <= 0.2 + 1e-9 && std::fabs(ext[1] - 6) <= 0.2 + 1e-9);
  QVERIFY(std::fabs(ext[2] - 6) <= 0.5 + 1e-9);
  QVERIFY(std::fabs(equivalentRadius(r.segment) - equivalentRadius(ball(g, c, 6))) <= 0.2);
}

void TestEditorMorphology::shrinkBall() {
  for (const ImageGeometry& g : {grid({40, 40, 40}, {0.5, 0.5, 0.5}), grid({50, 50, 20}, {0.4, 0.4, 1.0})}) {
    const Index3 c{g.dims[0] / 2, g.dims[1] / 2, g.dims[2] / 2};
    const BinaryMask b6 = ball(g, c, 6);
    const EffectResult r = MarginEffect(-1.5).apply({b6, nullptr, nullptr}, {});
    // Kept: the voxels more than 1.5 mm from every voxel outside the ball.
    const double half = std::max({g.spacing[0], g.spacing[1], g.spacing[2]}) / 2;
    QVERIFY(contains(b6, r.segment));
    QVERIFY(contains(ball(g, c, 4.5 + half), r.segment));
    QVERIFY(contains(r.segment, ball(g, c, 4.5 - half)));
    QVERIFY(std::fabs(equivalentRadius(r.segment) - equivalentRadius(ball(g, c, 4.5))) <= half);
    // Shrinking by more than the radius leaves nothing.
    QCOMPARE(MarginEffect(-7).apply({b6, nullptr, nullptr}, {}).segment.count(), std::size_t(0));
  }
}

void TestEditorMorphology::marginAtTheGridBorder() {
  const ImageGeometry g = grid({10, 10, 10}, {1, 1, 1});
  // A slab on the i = 0 face: shrinking eats it from i = 3's side only (outside the grid is not
  // background), growing stops at the grid.
  const BinaryMask slab = block(g, {0, 0, 0}, {3, 9, 9});
  QVERIFY(MarginEffect(-1).apply({slab, nullptr, nullptr}, {}).segment == block(g, {0, 0, 0}, {2, 9, 9}));
  QVERIFY(MarginEffect(2).apply({slab, nullptr, nullptr}, {}).segment == block(g, {0, 0, 0}, {5, 9, 9}));
  const BinaryMask full = block(g, {0, 0, 0}, {9, 9, 9});
  QVERIFY(MarginEffect(-3).apply({full, nullptr, nullptr}, {}).segment == full);
  QVERIFY(MarginEffect(3).apply({BinaryMask(g), nullptr, nullptr}, {}).segment.count() == 0);
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MarginEffect(0));
}

void TestEditorMorphology::smoothingRadiusFollowsSlicer() {
  // Slicer: odd kernel of round((mm / spacing + 1) / 2) * 2 - 1 voxels; radius = (size - 1) / 2.
  QCOMPARE(smoothingRadius(grid({1, 1, 1}, {1, 1, 1}), 3), (Index3{1, 1, 1}));
  QCOMPARE(smoothingRadius(grid({1, 1, 1}, {1, 1, 1}), 1), (Index3{0, 0, 0}));
  QCOMPARE(smoothingRadius(grid({1, 1, 1}, {0.5, 0.5, 2}), 3), (Index3{3, 3, 0}));  // 7, 7, 1 voxels
  QCOMPARE(smoothingRadius(grid({1, 1, 1}, {0.2877, 0.2877, 0.2869}), 2), (Index3{3, 3, 3}));
  // A kernel under one voxel does nothing.
  const ImageGeometry g = grid({8, 8, 8}, {1, 1, 1});
  BinaryMask spike = block(g, {2, 2, 2}, {5, 5, 5});
  spike.set(6, 3, 3, true);
  QVERIFY(SmoothingEffect(SmoothingMethod::Median, 0.5).apply({spike, nullptr, nullptr}, {}).segment == spike);
}

void TestEditorMorphology::medianRemovesSpikesAndFillsHoles() {
  const ImageGeometry g = grid({16, 16, 16}, {1, 1, 1});
  const BinaryMask cube = block(g, {4, 4, 4}, {11, 11, 11});
  BinaryMask noisy = cube;
  noisy.set(12, 8, 8, true);   // one-voxel spike on a face
  noisy.set(7, 7, 7, false);   // one-voxel hole inside
  const EffectResult r = SmoothingEffect(SmoothingMethod::Median, 3).apply({noisy, nullptr, nullptr}, {});
  QVERIFY(!r.segment.at(12, 8, 8));
  QVERIFY(r.segment.at(7, 7, 7));
  // The cube's faces and interior stay; only its edges, where most of a 3x3x3 neighbourhood is
  // outside, may round off.
  QVERIFY(contains(cube, r.segment));
  QVERIFY(contains(r.segment, block(g, {5, 5, 5}, {10, 10, 10})));
  QVERIFY(r.segment.at(4, 8, 8) && r.segment.at(11, 8, 8));
}

void TestEditorMorphology::openingAndClosing() {
  const ImageGeometry g = grid({24, 16, 16}, {1, 1, 1});
  // Opening: a one-voxel-thick line sticking out of a cube goes, the cube's core stays.
  BinaryMask withLine = block(g, {3, 3, 3}, {10, 10, 10});
  for (int i = 11; i < 20; ++i) withLine.set(i, 6, 6, true);
  const EffectResult open = SmoothingEffect(SmoothingMethod::Opening, 3).apply({withLine, nullptr, nullptr}, {});
  for (int i = 11; i < 20; ++i) QVERIFY(!open.segment.at(i, 6, 6));
  QVERIFY(contains(withLine, open.segment));
  QVERIFY(contains(open.segment, block(g, {4, 4, 4}, {9, 9, 9})));
  // Closing: a one-voxel gap between two blocks is bridged, nothing of the blocks is lost and
  // nothing grows beyond their joint box.
  const BinaryMask two = unite(block(g, {2, 3, 3}, {8, 10, 10}), block(g, {10, 3, 3}, {16, 10, 10}));
  const EffectResult close = SmoothingEffect(SmoothingMethod::Closing, 3).apply({two, nullptr, nullptr}, {});
  QVERIFY(contains(close.segment, two));
  for (int j = 4; j <= 9; ++j)
    for (int k = 4; k <= 9; ++k) QVERIFY(close.segment.at(9, j, k));
  QVERIFY(contains(block(g, {2, 3, 3}, {16, 10, 10}), close.segment));
  // Closing near the grid border does not eat into the segment (safe border).
  const BinaryMask edge = block(g, {0, 0, 0}, {5, 5, 5});
  QVERIFY(SmoothingEffect(SmoothingMethod::Closing, 3).apply({edge, nullptr, nullptr}, {}).segment == edge);
}

namespace {

// A disc of radius r mm around (ci, cj) on slice k.
void disc(BinaryMask& m, int k, double ci, double cj, double r) {
  const ImageGeometry& g = m.geometry();
  for (int j = 0; j < g.dims[1]; ++j)
    for (int i = 0; i < g.dims[0]; ++i)
      if (std::hypot((i - ci) * g.spacing[0], (j - cj) * g.spacing[1]) <= r) m.set(i, j, k, true);
}

std::size_t sliceCount(const BinaryMask& m, int k) {
  std::size_t n = 0;
  for (int j = 0; j < m.geometry().dims[1]; ++j)
    for (int i = 0; i < m.geometry().dims[0]; ++i) n += m.at(i, j, k) ? 1 : 0;
  return n;
}

}  // namespace

void TestEditorMorphology::fillBetweenIdenticalCircles() {
  const ImageGeometry g = grid({40, 40, 10}, {0.5, 0.5, 1.5});
  BinaryMask drawn(g);
  disc(drawn, 2, 20, 20, 6);
  disc(drawn, 6, 20, 20, 6);  // four slices apart
  QCOMPARE(fillAxisOf(drawn), 2);
  const EffectResult r = FillBetweenSlicesEffect().apply({drawn, nullptr, nullptr}, {});
  BinaryMask expected = drawn;
  for (int k = 3; k <= 5; ++k) disc(expected, k, 20, 20, 6);
  QVERIFY(r.segment == expected);  // the same circle on every slice between, nothing outside
  QCOMPARE(sliceCount(r.segment, 1), std::size_t(0));
  QCOMPARE(sliceCount(r.segment, 7), std::size_t(0));
}

void TestEditorMorphology::fillBetweenGrowingCircles() {
  const ImageGeometry g = grid({60, 60, 12}, {0.5, 0.5, 1.0});
  BinaryMask drawn(g);
  disc(drawn, 3, 30, 30, 4);
  disc(drawn, 7, 32, 30, 8);  // radius 4 -> 8 mm, centre moves 1 mm along i
  const EffectResult r = FillBetweenSlicesEffect().apply({drawn, nullptr, nullptr}, {});
  for (int k = 3; k <= 7; ++k) {
    const double t = (k - 3) / 4.0, radius = 4 + 4 * t, ci = 30 + 2 * t;
    BinaryMask ideal(g);
    disc(ideal, k, ci, 30, radius);
    const double got = double(sliceCount(r.segment, k)), want = double(sliceCount(ideal, k));
    // The blend of two distance maps moves the contour linearly: area within the discrete
    // circles' own half-voxel uncertainty (2 * pi * r * 0.25 mm over the area).
    const double tolerance = 2 * M_PI * radius * 0.25 / (0.25 * 0.25) + 1;
    QVERIFY2(std::fabs(got - want) <= tolerance, qPrintable(QString("slice %1: %2 vs %3").arg(k).arg(got).arg(want)));
    // Every filled voxel lies within half a voxel of the ideal circle.
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i)
        if (r.segment.at(i, j, k)) QVERIFY(std::hypot((i - ci) * 0.5, (j - 30) * 0.5) <= radius + 0.5);
  }
  QVERIFY(r.segment.at(30, 30, 3) == drawn.at(30, 30, 3));
  QCOMPARE(sliceCount(r.segment, 3), sliceCount(drawn, 3));
  QCOMPARE(sliceCount(r.segment, 7), sliceCount(drawn, 7));
  QCOMPARE(sliceCount(r.segment, 8), std::size_t(0));
}

void TestEditorMorphology::fillAlongAnotherAxis() {
  // Two squares drawn on slices j = 2 and j = 7: the effect finds axis j and fills 3..6.
  const ImageGeometry g = grid({12, 12, 12}, {1, 1, 1});
  BinaryMask drawn(g);
  for (int j : {2, 7})
    for (int k = 3; k <= 8; ++k)
      for (int i = 4; i <= 9; ++i) drawn.set(i, j, k, true);
  QCOMPARE(fillAxisOf(drawn), 1);
  const EffectResult r = FillBetweenSlicesEffect().apply({drawn, nullptr, nullptr}, {});
  QVERIFY(r.segment == block(g, {4, 2, 3}, {9, 7, 8}));
  // Told to use axis k, where nothing is missing, it changes nothing.
  QVERIFY(FillBetweenSlicesEffect(2).apply({drawn, nullptr, nullptr}, {}).segment == drawn);
  // One drawn slice: nothing to fill between.
  BinaryMask one(g);
  disc(one, 5, 6, 6, 3);
  QCOMPARE(fillAxisOf(one), -1);
  QVERIFY(FillBetweenSlicesEffect().apply({one, nullptr, nullptr}, {}).segment == one);
}

QTEST_APPLESS_MAIN(TestEditorMorphology)
#include "test_editor_morphology.moc"
