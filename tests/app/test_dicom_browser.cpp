// The DICOM browser dock on the real MR series: the scan lists Patient > Study > Series, the
// preview decodes in the background, and loading puts the series in the document.
#include <QSignalSpy>
#include <QStandardItemModel>
#include <QTreeView>
#include <QtTest>

#include "app/DicomBrowserDock.h"
#include "model/Document.h"
#include "support/GuiTestMain.h"

using namespace fivrs;

namespace {
const QString kMrSeries = QString(FIVRS_SHARED_DATA_DIR) + "/dicom-mr-series";
}

class TestDicomBrowser : public QObject {
  Q_OBJECT
 private slots:
  void listsAndLoadsTheMrSeries() {
    Document doc;
    DicomBrowserDock dock(&doc);
    dock.show();
    QSignalSpy listed(&dock, &DicomBrowserDock::listingReady);
    dock.scan(kMrSeries);
    QVERIFY(listed.wait(60000));
    QCOMPARE(dock.series().size(), std::size_t(1));
    const DicomSeriesInfo& s = dock.series()[0];
    QCOMPARE(s.modality, std::string("MR"));
    QCOMPARE(s.images, 20);
    // Patient > study > series.
    auto* model = qobject_cast<QStandardItemModel*>(dock.tree()->model());
    QCOMPARE(model->rowCount(), 1);
    QStandardItem* study = model->item(0)->child(0);
    QVERIFY(study);
    QStandardItem* series = study->child(0);
    QVERIFY(series);
    QCOMPARE(study->child(0, 1)->text(), QString::fromStdString(s.seriesUid));

    QSignalSpy loaded(&dock, &DicomBrowserDock::seriesLoaded);
    dock.loadSeries(QString::fromStdString(s.seriesUid));
    QVERIFY(loaded.count() == 1 || loaded.wait(60000));
    QVERIFY2(loaded.at(0).at(1).toBool(), qPrintable(loaded.at(0).at(2).toString()));
    QCOMPARE(doc.datasetCount(), 1);
    QCOMPARE(doc.activeDataset()->geometry().dims, (Index3{256, 256, 20}));
    // The browser shows patient names; the loaded data set must not carry them.
    QVERIFY(doc.activeDataset()->name.find(s.patientName.empty() ? "\x01" : s.patientName) == std::string::npos);
  }

  void aFolderWithoutDicomSaysSo() {
    Document doc;
    DicomBrowserDock dock(&doc);
    QSignalSpy listed(&dock, &DicomBrowserDock::listingReady);
    QTemporaryDir empty;
    dock.scan(empty.path());
    QVERIFY(listed.wait(30000));
    QVERIFY(dock.series().empty());
    QVERIFY(!dock.busy());
  }
};

FIVRS_GUI_TEST_MAIN(TestDicomBrowser)
#include "test_dicom_browser.moc"
