// Slice pixels from a synthetic data set with known voxels: orientation, window/level, overlay.
#include <QtTest>

#include "core/SliceImager.h"
#include "support/SyntheticDataset.h"

using namespace fivrs;

namespace {
uint32_t red(uint32_t p) { return (p >> 16) & 0xff; }
uint32_t blue(uint32_t p) { return p & 0xff; }
}  // namespace

class TestSliceImager : public QObject {
  Q_OBJECT
 private slots:
  void axesFollowRadiologicalConvention() {
    ImageGeometry g;
    g.dims = {10, 20, 30};
    SliceAxes ax = SliceAxes::forOrientation(SliceOrientation::Axial, g);
    QCOMPARE(ax.horizontal, 0); QCOMPARE(ax.vertical, 1); QCOMPARE(ax.normal, 2);
    QVERIFY(!ax.flipHorizontal); QVERIFY(!ax.flipVertical);
    SliceAxes co = SliceAxes::forOrientation(SliceOrientation::Coronal, g);
    QCOMPARE(co.horizontal, 0); QCOMPARE(co.vertical, 2); QCOMPARE(co.normal, 1);
    QVERIFY(co.flipVertical);  // superior (+k) at the top
    SliceAxes sa = SliceAxes::forOrientation(SliceOrientation::Sagittal, g);
    QCOMPARE(sa.horizontal, 1); QCOMPARE(sa.vertical, 2); QCOMPARE(sa.normal, 0);
    QVERIFY(!sa.flipHorizontal); QVERIFY(sa.flipVertical);
    QCOMPARE(sa.width(g), 20); QCOMPARE(sa.height(g), 30); QCOMPARE(sa.sliceCount(g), 10);

    // A volume stored right-to-left (x direction -1, like an RAS file converted to LPS) is
    // flipped back so the patient's right still shows on the left.
    g.direction = {-1, 0, 0, 0, 1, 0, 0, 0, 1};
    ax = SliceAxes::forOrientation(SliceOrientation::Axial, g);
    QVERIFY(ax.flipHorizontal);
    // Axes permuted (i runs superior): axial normal must be i.
    g.direction = {0, 1, 0, 0, 0, 1, 1, 0, 0};
    ax = SliceAxes::forOrientation(SliceOrientation::Axial, g);
    QCOMPARE(ax.normal, 0);
    QCOMPARE(ax.horizontal, 1);
    QCOMPARE(ax.vertical, 2);
  }

  void voxelAtAndPixelOfAreInverse() {
    ImageGeometry g;
    g.dims = {7, 5, 3};
    for (auto o : {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal}) {
      const SliceAxes a = SliceAxes::forOrientation(o, g);
      for (int y = 0; y < a.height(g); ++y)
        for (int x = 0; x < a.width(g); ++x) {
          const Index3 ijk = a.voxelAt(g, x, y, 1);
          QVERIFY(g.contains(ijk));
          int px, py, s;
          a.pixelOf(g, ijk, &px, &py, &s);
          QCOMPARE(px, x); QCOMPARE(py, y); QCOMPARE(s, 1);
        }
    }
  }

  void windowLevelMapsIntensities() {
    auto d = test::makeBoxesDataset();
    SliceDisplaySettings display;
    display.overlayFill.set(false);
    display.overlayOutline.set(false);
    display.windowLevel.set({200.0, 100.0});  // 0 -> black, 200 -> white
    const SliceAxes a = SliceAxes::forOrientation(SliceOrientation::Axial, d->geometry());
    const SliceImage img = SliceImager::render(*d, a, 0, display);
    QCOMPARE(img.width, 20); QCOMPARE(img.height, 16);
    QCOMPARE(img.pixelWidthMm, 1.0);
    QCOMPARE(img.pixel(0, 0), 0xff000000u);            // value 0
    QVERIFY(qAbs(int(red(img.pixel(10, 0))) - 128) <= 1);  // value 100 at the level: mid grey
    QCOMPARE(img.pixel(19, 15), 0xffffffffu);          // value 205 above the window
    const SliceImage co = SliceImager::render(*d, SliceAxes::forOrientation(SliceOrientation::Coronal, d->geometry()), 3, display);
    QCOMPARE(co.height, 12);
    QCOMPARE(co.pixelHeightMm, 2.0);
  }

  void overlayFillOutlineAndVisibility() {
    auto d = test::makeBoxesDataset();
    SliceDisplaySettings display;
    display.windowLevel.set({1.0, -1000.0});  // every voxel (>= 0) is above the window: white
    display.overlayOpacity.set(1.0);
    const SliceAxes a = SliceAxes::forOrientation(SliceOrientation::Axial, d->geometry());
    // Slice k=4 holds both boxes; bone at i,j in [2,8), nerve at i [12,16) j [10,14).
    SliceImage img = SliceImager::render(*d, a, 4, display);
    QCOMPARE(img.pixel(4, 4), 0xffff0000u);   // bone interior: pure red at opacity 1
    QCOMPARE(img.pixel(13, 11), 0xffffff00u); // nerve: yellow
    QCOMPARE(img.pixel(0, 0), 0xffffffffu);   // background untouched

    display.overlayOpacity.set(0.5);
    img = SliceImager::render(*d, a, 4, display);
    QCOMPARE(img.pixel(4, 4), 0xffff8080u);   // half red over white
    QCOMPARE(img.pixel(2, 4), 0xffff0000u);   // outline pixel stays at full segment opacity
    display.overlayOutline.set(false);
    img = SliceImager::render(*d, a, 4, display);
    QCOMPARE(img.pixel(2, 4), 0xffff8080u);

    d->segmentation->segments()[0].visible2D = false;
    img = SliceImager::render(*d, a, 4, display);
    QCOMPARE(img.pixel(4, 4), 0xffffffffu);   // hidden segment: intensity only
    QCOMPARE(red(img.pixel(13, 11)), 255u);
    QVERIFY(blue(img.pixel(13, 11)) < 200u);  // nerve still shown

    d->segmentation->segments()[1].opacity = 0.0;
    img = SliceImager::render(*d, a, 4, display);
    QCOMPARE(img.pixel(13, 11), 0xffffffffu);
  }

  void coronalAndSagittalPlaceLabelsCorrectly() {
    auto d = test::makeBoxesDataset();
    SliceDisplaySettings display;
    display.windowLevel.set({1.0, -1000.0});
    display.overlayOpacity.set(1.0);
    const ImageGeometry& g = d->geometry();
    const SliceAxes co = SliceAxes::forOrientation(SliceOrientation::Coronal, g);
    // Coronal slice j=11 cuts the nerve: i in [12,16), k in [4,6). k=4 is row 12-1-4 = 7.
    SliceImage img = SliceImager::render(*d, co, 11, display);
    QCOMPARE(img.pixel(13, 7), 0xffffff00u);
    QCOMPARE(img.pixel(13, 4), 0xffffffffu);
    const SliceAxes sa = SliceAxes::forOrientation(SliceOrientation::Sagittal, g);
    img = SliceImager::render(*d, sa, 5, display);   // i=5 cuts the bone box: j,k in [2,8)
    QCOMPARE(img.pixel(4, 12 - 1 - 4), 0xffff0000u);
    QCOMPARE(img.pixel(12, 12 - 1 - 4), 0xffffffffu);
  }

  void labelFilesDrawOverBlack() {
    auto d = test::makeBoxesDataset();
    d->image = d->segmentation->layerPtr(0);  // as seg.nrrd and FIVRS stacks load
    SliceDisplaySettings display;
    display.overlayOpacity.set(1.0);
    const SliceAxes a = SliceAxes::forOrientation(SliceOrientation::Axial, d->geometry());
    const SliceImage img = SliceImager::render(*d, a, 4, display);
    QCOMPARE(img.pixel(0, 0), 0xff000000u);   // unlabelled: black, whatever the window
    QCOMPARE(img.pixel(4, 4), 0xffff0000u);   // labels drawn as usual
  }

  void outOfRangeSliceIsBlackNotACrash() {
    auto d = test::makeBoxesDataset();
    SliceDisplaySettings display;
    const SliceAxes a = SliceAxes::forOrientation(SliceOrientation::Axial, d->geometry());
    const SliceImage img = SliceImager::render(*d, a, 99, display);
    QCOMPARE(img.argb.size(), std::size_t(20 * 16));
    QCOMPARE(img.pixel(3, 3), 0xff000000u);
  }
};

QTEST_APPLESS_MAIN(TestSliceImager)
#include "test_slice_imager.moc"
