// Slice views on screen (Xvfb): overlay colours at known voxels, linked crosshair, scrolling,
// window/level, and a render baseline.
#include <QSignalSpy>
#include <QtTest>

#include "ImageCompare.h"
#include "model/Document.h"
#include "support/GuiTestMain.h"
#include "support/SyntheticDataset.h"
#include "widgets/SliceView.h"

using namespace fivrs;

namespace {
QColor canvasColorAtVoxel(SliceView& view, const Index3& ijk) {
  const QImage shot = view.canvas()->grab().toImage();
  const QPointF p = view.canvasPositionOfVoxel(ijk) * shot.devicePixelRatio();
  return shot.pixelColor(p.toPoint());
}

struct Fixture {
  Document doc;
  SliceView axial{&doc, SliceOrientation::Axial};
  SliceView coronal{&doc, SliceOrientation::Coronal};
  SliceView sagittal{&doc, SliceOrientation::Sagittal};
  Fixture() {
    doc.addDataset(test::makeBoxesDataset());
    doc.sliceDisplay.windowLevel.set({400.0, 100.0});
    doc.sliceDisplay.overlayOpacity.set(1.0);
    for (SliceView* v : {&axial, &coronal, &sagittal}) {
      v->resize(320, 300);
      v->show();
      QVERIFY(QTest::qWaitForWindowExposed(v));
    }
    // Through the middle of both boxes: bone k in [2,8), nerve k in [4,6).
    doc.crosshair.set(doc.activeDataset()->geometry().indexToPhysical({13, 11, 4}));
  }
};
}  // namespace

class TestSliceView : public QObject {
  Q_OBJECT
 private slots:
  void overlayColourAtKnownVoxels() {
    Fixture f;
    QCOMPARE(f.axial.sliceIndex(), 4);
    QCOMPARE(canvasColorAtVoxel(f.axial, {4, 4, 4}), QColor(255, 0, 0));    // bone, opaque fill
    QCOMPARE(canvasColorAtVoxel(f.axial, {13, 11, 4}), QColor(255, 255, 0)); // nerve
    const QColor background = canvasColorAtVoxel(f.axial, {18, 1, 4});      // CT value 181, grey
    QCOMPARE(background.red(), background.blue());
    QVERIFY(qAbs(background.red() - qRound((181 - (100 - 200)) * 255.0 / 400)) <= 2);
    // Coronal slice j=11: the nerve at i=13, k=4; sagittal i=13: the nerve at j=11, k=4.
    QCOMPARE(canvasColorAtVoxel(f.coronal, {13, 11, 4}), QColor(255, 255, 0));
    QCOMPARE(canvasColorAtVoxel(f.sagittal, {13, 11, 4}), QColor(255, 255, 0));
  }

  void hidingASegmentChangesThePixels() {
    Fixture f;
    const QImage before = f.axial.canvas()->grab().toImage();
    f.doc.setSegmentVisible2D(0, false);
    const QImage hidden = f.axial.canvas()->grab().toImage();
    QVERIFY(before != hidden);
    QVERIFY(canvasColorAtVoxel(f.axial, {4, 4, 4}) != QColor(255, 0, 0));
    QCOMPARE(canvasColorAtVoxel(f.axial, {13, 11, 4}), QColor(255, 255, 0));  // the other stays
    f.doc.setSegmentVisible2D(0, true);
    QCOMPARE(f.axial.canvas()->grab().toImage(), before);
  }

  void clickMovesTheLinkedCrosshair() {
    Fixture f;
    const Index3 target{5, 3, 4};
    QTest::mouseClick(f.axial.canvas(), Qt::LeftButton, {}, f.axial.canvasPositionOfVoxel(target).toPoint());
    const Index3 now = f.doc.activeDataset()->geometry().physicalToNearestIndex(f.doc.crosshair.get());
    QCOMPARE(now, target);
    QCOMPARE(f.coronal.sliceIndex(), 3);   // coronal slices along j
    QCOMPARE(f.sagittal.sliceIndex(), 5);  // sagittal slices along i
    QCOMPARE(f.axial.sliceIndex(), 4);     // the clicked view keeps its slice
  }

  void wheelAndKeysScroll() {
    Fixture f;
    QWheelEvent up(QPointF(100, 100), f.axial.canvas()->mapToGlobal(QPointF(100, 100)), {}, {0, 120},
                   Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(f.axial.canvas(), &up);
    QCOMPARE(f.axial.sliceIndex(), 5);
    QTest::keyClick(f.axial.canvas(), Qt::Key_Down);
    QTest::keyClick(f.axial.canvas(), Qt::Key_Down);
    QCOMPARE(f.axial.sliceIndex(), 3);
    f.axial.setSliceIndex(999);  // clamped to the last slice
    QCOMPARE(f.axial.sliceIndex(), 11);
    QCOMPARE(f.axial.sliceCount(), 12);
  }

  void rightDragSetsWindowLevel() {
    Fixture f;
    const WindowLevel before = f.doc.sliceDisplay.windowLevel.get();
    QTest::mousePress(f.axial.canvas(), Qt::RightButton, {}, QPoint(100, 100));
    QMouseEvent move(QEvent::MouseMove, QPointF(160, 80), f.axial.canvas()->mapToGlobal(QPointF(160, 80)),
                     Qt::NoButton, Qt::RightButton, Qt::NoModifier);
    QApplication::sendEvent(f.axial.canvas(), &move);
    QTest::mouseRelease(f.axial.canvas(), Qt::RightButton, {}, QPoint(160, 80));
    const WindowLevel after = f.doc.sliceDisplay.windowLevel.get();
    QVERIFY(after.window > before.window);  // dragged right: wider
    QVERIFY(after.level > before.level);    // dragged up: brighter level
  }

  void emptyDocumentShowsAHint() {
    Document doc;
    SliceView view(&doc, SliceOrientation::Axial);
    view.resize(200, 200);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QCOMPARE(view.sliceIndex(), -1);
    view.setSliceIndex(3);  // no data: ignored
    QVERIFY(!view.canvas()->grab().isNull());
  }

  void axialBaseline() {
    Fixture f;
    f.doc.sliceDisplay.overlayOpacity.set(0.5);
    f.axial.resize(300, 300);
    QApplication::processEvents();
    const QImage shot = f.axial.canvas()->grab().toImage();
    FIVRS_COMPARE_BASELINE(shot, "slice_axial");
  }
};

FIVRS_GUI_TEST_MAIN(TestSliceView)
#include "test_slice_view.moc"
