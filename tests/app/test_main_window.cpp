// The workstation window on the demo anatomy (Xvfb): docks, persisted layout, linked views,
// segment edits reaching every view, and bad input handled without losing anything.
#include <QAction>
#include <QDockWidget>
#include <QSettings>
#include <QTemporaryDir>
#include <QTableView>
#include <QtTest>

#include "ImageCompare.h"
#include "app/MainWindow.h"
#include "model/Document.h"
#include "model/SegmentTableModel.h"
#include "support/GuiTestMain.h"
#include "widgets/SegmentsPanel.h"
#include "widgets/SliceView.h"
#include "widgets/View3DWidget.h"

using namespace fivrs;

namespace {
// A coarse demo keeps the test quick; the anatomy is the same at every spacing.
const QString kDemo = "demo:temporal-bone?spacing=0.5";

int segmentNamed(const Document& doc, const std::string& part) {
  for (int s = 0; s < doc.segmentCount(); ++s)
    if (doc.segment(s)->name.find(part) != std::string::npos) return s;
  return -1;
}

int distinctColours(const QImage& image) {
  QSet<QRgb> seen;
  const QImage small = image.scaled(image.width() / 2, image.height() / 2).convertToFormat(QImage::Format_RGB32);
  for (int y = 0; y < small.height(); ++y)
    for (int x = 0; x < small.width(); ++x) seen.insert(small.pixel(x, y));
  return seen.size();
}
}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT
 private slots:
  void init() { QSettings().clear(); }

  void opensDemoInEveryView() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QString error;
    QVERIFY2(w.openPath(kDemo, &error), qPrintable(error));
    QCOMPARE(w.document()->datasetCount(), 1);
    QVERIFY(w.document()->segmentCount() >= 7);
    QCOMPARE(w.segmentsPanel()->model()->rowCount(), w.document()->segmentCount());
    for (auto o : {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal})
      QVERIFY(w.sliceView(o)->sliceIndex() >= 0);
    QTRY_VERIFY_WITH_TIMEOUT(!w.view3D()->grabRendered().isNull(), 20000);
    const QImage shot = w.grab().toImage();
    QVERIFY(shot.width() >= 800 && shot.height() >= 600);
    QVERIFY2(distinctColours(shot) > 300, "the window looks empty");
    QCOMPARE(w.recentPaths().value(0), kDemo);
  }

  void hidingASegmentUpdatesSliceAnd3D() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QString error;
    QVERIFY2(w.openPath(kDemo, &error), qPrintable(error));
    const int bone = segmentNamed(*w.document(), "Bone");
    QVERIFY(bone >= 0);
    SliceView* axial = w.sliceView(SliceOrientation::Axial);
    w.view3D()->render();
    const QImage slice0 = axial->canvas()->grab().toImage();
    const QImage view0 = w.view3D()->grabRendered();
    SegmentTableModel* model = w.segmentsPanel()->model();
    // Through the panel's model, as a click on the check boxes does.
    QVERIFY(model->setData(model->index(bone, SegmentTableModel::Visible2D), Qt::Unchecked, Qt::CheckStateRole));
    QVERIFY(model->setData(model->index(bone, SegmentTableModel::Visible3D), Qt::Unchecked, Qt::CheckStateRole));
    w.view3D()->render();
    const QImage slice1 = axial->canvas()->grab().toImage();
    const QImage view1 = w.view3D()->grabRendered();
    QVERIFY(slice0 != slice1);
    const test::ImageDiff d = test::compareImages(view0, view1, 30);
    QVERIFY2(d.fractionDiffering > 0.01, qPrintable(QString("3D view barely changed: %1").arg(d.fractionDiffering)));
  }

  void clickInOneViewMovesTheOthers() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QString error;
    QVERIFY2(w.openPath(kDemo, &error), qPrintable(error));
    SliceView* axial = w.sliceView(SliceOrientation::Axial);
    const Index3 target{20, 60, axial->sliceIndex()};
    QTest::mouseClick(axial->canvas(), Qt::LeftButton, {}, axial->canvasPositionOfVoxel(target).toPoint());
    QCOMPARE(w.sliceView(SliceOrientation::Coronal)->sliceIndex(), 60);
    QCOMPARE(w.sliceView(SliceOrientation::Sagittal)->sliceIndex(), 20);
  }

  void dockLayoutRoundTrips() {
    {
      MainWindow w;
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      QCOMPARE(w.docks().size(), 15);  // 3D, 3 slices, data, segments, segment editor, DICOM, PACS, rendering, drill, devices, metrics, recordings, session
      QDockWidget* segments = w.dock("dock-segments");
      QDockWidget* coronal = w.dock("dock-coronal");
      QVERIFY(segments && coronal);
      segments->setFloating(true);
      segments->move(40, 40);
      coronal->close();
      QApplication::processEvents();
      w.close();  // persists the layout
    }
    {
      MainWindow w;
      w.restoreLayoutSettings();
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      QVERIFY(w.dock("dock-segments")->isFloating());
      QVERIFY(!w.dock("dock-coronal")->toggleViewAction()->isChecked());
      QVERIFY(w.dock("dock-3d")->isVisible());
      w.resetLayout();
      QApplication::processEvents();
      for (QDockWidget* d : w.docks()) {
        // Shown, or a tab behind another dock: its View menu entry is ticked either way.
        QVERIFY2(d->toggleViewAction()->isChecked(), qPrintable(d->objectName()));
        QVERIFY2(!d->isFloating(), qPrintable(d->objectName()));
      }
    }
  }

  void savesAndReopensSegmentations() {
    MainWindow w;
    QString error;
    QVERIFY2(w.openPath(kDemo, &error), qPrintable(error));
    const auto counts = w.document()->segmentVoxelCounts(0);
    QTemporaryDir dir;
    const QString seg = dir.filePath("demo.seg.nrrd");
    QVERIFY2(w.saveSegmentation(seg, &error), qPrintable(error));
    QVERIFY2(w.openSegmentationForActive(seg, &error), qPrintable(error));
    QCOMPARE(w.document()->segmentVoxelCounts(0), counts);
    QVERIFY(!w.saveSegmentation(dir.filePath("demo.txt"), &error));
    QVERIFY2(error.contains(".seg.nrrd"), qPrintable(error));

    // The real Slicer pair: the CT and the segmentation made on it.
    const QString data = QString(FIVRS_SHARED_DATA_DIR) + "/slicer-segmentation/";
    QVERIFY2(w.openPath(data + "CTChest4.nrrd", &error), qPrintable(error));
    QCOMPARE(w.document()->segmentCount(), 0);
    QVERIFY2(w.openSegmentationForActive(data + "Segmentation.seg.nrrd", &error), qPrintable(error));
    QCOMPARE(w.document()->segmentCount(), 7);
    std::size_t labelled = 0;
    for (std::size_t c : w.document()->segmentVoxelCounts(w.document()->activeIndex())) labelled += c;
    QVERIFY(labelled > 1000);
    QCOMPARE(w.segmentsPanel()->model()->rowCount(), 7);
  }

  void loadsInTheBackground() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.openPathInBackground(kDemo);
    QTRY_COMPARE_WITH_TIMEOUT(w.document()->datasetCount(), 1, 30000);
    QVERIFY(w.document()->segmentCount() >= 7);
  }

  void badPathGetsAClearErrorAndKeepsWhatIsLoaded() {
    MainWindow w;
    QString error;
    QVERIFY2(w.openPath(kDemo, &error), qPrintable(error));
    const auto before = w.document()->activeDataset();
    QVERIFY(!w.openPath("/no/such/scan.nrrd", &error));
    QVERIFY2(error.contains("/no/such/scan.nrrd"), qPrintable(error));
    QVERIFY(!w.openPath("demo:temporal-bone?spacing=9", &error));
    QVERIFY2(error.contains("spacing"), qPrintable(error));
    QCOMPARE(w.document()->datasetCount(), 1);
    QCOMPARE(w.document()->activeDataset(), before);
  }
};

FIVRS_GUI_TEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
