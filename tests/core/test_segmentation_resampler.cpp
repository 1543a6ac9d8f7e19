// Segmentations onto reference grids: same grid untouched; other grids by nearest neighbour at
// the same physical places; no overlap refused.
#include <QtTest>

#include "core/SegmentationResampler.h"
#include "support/SyntheticDataset.h"

using namespace fivrs;

class TestSegmentationResampler : public QObject {
  Q_OBJECT
 private slots:
  void sameGridIsTakenAsIs() {
    auto ref = test::makeBoxesDataset();
    auto seg = test::makeBoxesDataset();
    const ResampleResult r = resampleSegmentationOnto(*seg->segmentation, ref->geometry());
    QVERIFY(!r.resampled);
    QCOMPARE(r.segmentation->layer(0).bytes(), seg->segmentation->layer(0).bytes());
  }

  void croppedExtentLandsAtTheSamePhysicalPlace() {
    auto ref = test::makeBoxesDataset();
    // A cropped segmentation: voxels 2..9 x 2..9 x 1..8 of the reference, as Slicer writes them.
    ImageGeometry crop = ref->geometry();
    crop.dims = {8, 8, 8};
    crop.origin = ref->geometry().indexToPhysical({2, 2, 1});
    Segmentation seg(crop, 1);
    seg.segments() = ref->segmentation->segments();
    for (int k = 0; k < 8; ++k)
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i)
          seg.layer(0).data<uint8_t>()[crop.linearIndex(i, j, k)] = ref->segmentation->layer(0).data<uint8_t>()[ref->geometry().linearIndex(i + 2, j + 2, k + 1)];
    const ResampleResult r = resampleSegmentationOnto(seg, ref->geometry());
    QVERIFY(r.resampled);
    // The bone box (i, j, k in [2, 8)) lies inside the crop: identical there, empty outside.
    QCOMPARE(r.segmentation->voxelCounts()[0], std::size_t(216));
    QCOMPARE(r.segmentation->layer(0).valueAt(4, 4, 4), 1.0);
    QCOMPARE(r.segmentation->layer(0).valueAt(13, 11, 4), 0.0);  // nerve was cropped away
  }

  void coarserGridUsesNearestNeighbour() {
    auto ref = test::makeBoxesDataset({20, 16, 12}, {1.0, 1.0, 2.0});
    ImageGeometry coarse = ref->geometry();
    coarse.dims = {10, 8, 6};
    coarse.spacing = {2.0, 2.0, 4.0};
    coarse.origin = ref->geometry().indexToPhysical({0.5, 0.5, 0.5});  // centres between fine voxels
    Segmentation seg(coarse, 1);
    seg.segments() = ref->segmentation->segments();
    seg.layer(0).data<uint8_t>()[coarse.linearIndex(3, 3, 2)] = 2;
    const ResampleResult r = resampleSegmentationOnto(seg, ref->geometry());
    // The coarse voxel covers fine voxels 6..7 x 6..7 x 4..5 (its centre is at 6.5, 6.5, 4.5).
    std::size_t n = 0;
    for (int k = 4; k <= 5; ++k)
      for (int j = 6; j <= 7; ++j)
        for (int i = 6; i <= 7; ++i) n += r.segmentation->layer(0).valueAt(i, j, k) == 2.0;
    QCOMPARE(n, std::size_t(8));
    QCOMPARE(r.segmentation->voxelCounts()[1], std::size_t(8));
  }

  void attachWarnsAndRefusesNoOverlap() {
    auto ref = test::makeBoxesDataset();
    auto src = test::makeBoxesDataset();
    ImageGeometry far = src->geometry();
    far.origin = {500, 500, 500};
    Dataset away = *src;
    away.segmentation = std::make_shared<Segmentation>(far, 1);
    away.segmentation->segments() = src->segmentation->segments();
    away.segmentation->layer(0).bytes() = src->segmentation->layer(0).bytes();
    std::string error;
    QVERIFY(!attachSegmentation(*ref, away, &error));
    QVERIFY2(error.find("does not overlap") != std::string::npos, error.c_str());

    Dataset shifted = *src;
    ImageGeometry g = src->geometry();
    g.origin[0] += 1.0;  // one voxel along i
    shifted.segmentation = std::make_shared<Segmentation>(g, 1);
    shifted.segmentation->segments() = src->segmentation->segments();
    shifted.segmentation->layer(0).bytes() = src->segmentation->layer(0).bytes();
    QVERIFY2(attachSegmentation(*ref, shifted, &error), error.c_str());
    QCOMPARE(ref->warnings.back().code, std::string("resampled"));
    QCOMPARE(ref->segmentation->layer(0).valueAt(8, 4, 4), 1.0);  // box moved by one voxel
    QCOMPARE(ref->segmentation->layer(0).valueAt(2, 4, 4), 0.0);
    Dataset none;
    none.name = "plain";
    QVERIFY(!attachSegmentation(*ref, none, &error));
  }
};

QTEST_APPLESS_MAIN(TestSegmentationResampler)
#include "test_segmentation_resampler.moc"
