// The Segment editor dock in the workstation (Xvfb), on the real CT of ../shared/data with no
// segmentation, the way #16 asks a new user to go: create a segmentation, threshold the bone
// (preset), undo and redo it exactly, paint a structure with the brush in the axial view and
// erase part of it, save it as .seg.nrrd and load it back, mark it critical and drill the result.
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "app/MainWindow.h"
#include "app/drilling/DrillSession.h"
#include "app/editor/SegmentEditorModel.h"
#include "app/editor/SegmentEditorPanel.h"
#include "io/DataSource.h"
#include "model/Document.h"
#include "support/GuiTestMain.h"
#include "widgets/SliceView.h"

using namespace fivrs;

namespace {

std::size_t labelled(const Dataset& d, int segment) {
  return d.segmentation->voxelCounts().at(std::size_t(segment));
}

std::size_t huBetween(const Volume& v, double lo, double hi) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < v.geometry().voxelCount(); ++i) n += v.valueAt(i) >= lo && v.valueAt(i) <= hi;
  return n;
}

}  // namespace

class TestSegmentEditorPanel : public QObject {
  Q_OBJECT
 private slots:
  void thresholdPaintSaveAndDrillACt() {
    MainWindow window;
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openPath(QString(FIVRS_SHARED_DATA_DIR) + "/slicer-segmentation/CTChest4.nrrd", &error), qPrintable(error));
    SegmentEditorPanel* panel = window.segmentEditor();
    SegmentEditorModel* model = panel->model();
    if (QDockWidget* d = window.dock("dock-segment-editor")) d->raise();
    QVERIFY(!model->ready());
    QTRY_VERIFY(panel->createButton()->isVisible());
    QTest::mouseClick(panel->createButton(), Qt::LeftButton);
    QVERIFY(model->ready());
    QCOMPARE(model->segmentCount(), 1);
    QVERIFY(model->hasIntensity());
    auto ct = window.document()->activeDataset();

    // Threshold with the bone preset (selected by default).
    panel->effectCombo()->setCurrentIndex(panel->effectCombo()->findText("Threshold"));
    QCOMPARE(panel->number("low")->value(), 226.0);
    QCOMPARE(panel->number("high")->value(), 3071.0);
    QSignalSpy finished(model, &SegmentEditorModel::finished);
    QVERIFY(panel->applyButton()->isEnabled());
    QTest::mouseClick(panel->applyButton(), Qt::LeftButton);
    QVERIFY(finished.wait(20000));
    QVERIFY2(finished.last().at(0).toBool(), qPrintable(finished.last().at(1).toString()));
    const std::size_t bone = huBetween(*ct->image, 226, 3071);
    QVERIFY(bone > 100);
    QCOMPARE(labelled(*ct, 0), bone);
    QVERIFY(panel->undoButton()->isEnabled());
    QTest::mouseClick(panel->undoButton(), Qt::LeftButton);
    QCOMPARE(labelled(*ct, 0), std::size_t(0));
    QTest::mouseClick(panel->redoButton(), Qt::LeftButton);
    QCOMPARE(labelled(*ct, 0), bone);

    // A second segment painted with a 20 mm brush in the axial view, then partly erased.
    model->addSegment("Marked");
    QCOMPARE(model->selected(), 1);
    QCOMPARE(panel->segmentList()->item(1)->text(), QString("Marked"));
    panel->effectCombo()->setCurrentIndex(panel->effectCombo()->findText("Paint"));
    panel->number("diameter")->setValue(20.0);
    SliceView* axial = window.sliceView(SliceOrientation::Axial);
    QVERIFY(axial->tool().pointer);
    QWidget* canvas = axial->canvas();
    const int k = axial->sliceIndex();
    const QPoint a = axial->canvasPositionOfVoxel({50, 64, k}).toPoint(), b = axial->canvasPositionOfVoxel({80, 64, k}).toPoint();
    QTest::mousePress(canvas, Qt::LeftButton, {}, a);
    for (int s = 1; s <= 10; ++s) {
      QMouseEvent move(QEvent::MouseMove, a + (b - a) * s / 10, canvas->mapToGlobal(a + (b - a) * s / 10), Qt::NoButton,
                       Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(canvas, &move);
    }
    QTest::mouseRelease(canvas, Qt::LeftButton, {}, b);
    QVERIFY(finished.wait(20000));
    QVERIFY2(finished.last().at(0).toBool(), qPrintable(finished.last().at(1).toString()));
    const std::size_t painted = labelled(*ct, 1);
    // A 20 mm sphere swept 30 voxels (91 mm) along the slice (voxels 3.05 x 3.05 x 10 mm): in
    // the slice itself a 20 mm wide band with round ends, 91 x 20 + pi x 10^2 = 2134 mm2, about
    // 230 voxels; the slices 10 mm away add at most their centre line.
    QVERIFY2(painted > 200 && painted < 330, qPrintable(QString::number(painted)));
    const QString shots = qEnvironmentVariable("FIVRS_TEST_SCREENSHOTS", QDir::tempPath());
    window.grab().save(shots + "/segment_editor.png");
    panel->effectCombo()->setCurrentIndex(panel->effectCombo()->findText("Erase"));
    QTest::mousePress(canvas, Qt::LeftButton, {}, b);
    QTest::mouseRelease(canvas, Qt::LeftButton, {}, b);
    QVERIFY(finished.wait(20000));
    QVERIFY(labelled(*ct, 1) < painted && labelled(*ct, 1) > 0);
    // Navigation again: the crosshair moves on a click.
    panel->effectCombo()->setCurrentIndex(0);
    QVERIFY(!axial->tool().pointer);

    // Saved as 3D Slicer writes it, and loaded back with both segments.
    QTemporaryDir dir;
    const QString out = dir.filePath("edited.seg.nrrd");
    QVERIFY2(window.saveSegmentation(out, &error), qPrintable(error));
    const LoadResult back = loadDataSource(out.toStdString());
    QVERIFY2(back.ok(), back.error.c_str());
    const auto& segs = back.datasets.front()->segmentation->segments();
    QCOMPARE(segs.size(), std::size_t(2));
    QCOMPARE(QString::fromStdString(segs[1].name), QString("Marked"));
    QVERIFY(back.datasets.front()->segmentation->voxelCounts() == ct->segmentation->voxelCounts());
    // Painting over bone took those voxels (overwrite other segments, the default).
    QVERIFY(labelled(*ct, 0) <= bone);

    // Drill the result: with "Marked" critical, the session knows a structure to warn about.
    window.document()->setSegmentCritical(1, true);
    DrillSession* session = window.drillSession();
    QVERIFY2(session->start(&error), qPrintable(error));
    QVERIFY(session->knowsCriticalStructures());
    session->stop();
  }
};

FIVRS_GUI_TEST_MAIN(TestSegmentEditorPanel)
#include "test_segment_editor_panel.moc"
