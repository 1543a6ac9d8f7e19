// The PACS dock as a user drives it, against a real Orthanc (tests/support/OrthancServer.h):
// Servers dialog Test, a search by patient ID, a study expanded to its series, Retrieve by C-GET
// and by C-MOVE into the local store with progress, the store listed again after a restart,
// Open giving the series' folder (which loads with the files' voxels), a push from a "scanner"
// listed as it arrives, Delete. The panel is also saved as a picture for a person to look at
// ($FIVRS_TEST_SCREENSHOTS or the temporary folder).
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>

#include <filesystem>

#include "app/pacs/PacsModel.h"
#include "app/pacs/PacsPanel.h"
#include "app/pacs/PacsServersDialog.h"
#include "io/DataSource.h"
#include "io/Sha256.h"
#include "io/pacs/PacsClient.h"
#include "support/DicomTestFiles.h"
#include "support/OrthancServer.h"

using namespace fivrs;
namespace fs = std::filesystem;
using test::filesUnder;
using test::voxelHash;

namespace {

const std::string kMrSeries = std::string(FIVRS_SHARED_DATA_DIR) + "/dicom-mr-series";

}  // namespace

class TestPacsPanel : public QObject {
  Q_OBJECT
  std::unique_ptr<test::OrthancServer> orthanc_;
  QTemporaryDir store_;

  PacsSettings settings() const {
    PacsSettings s;
    s.servers.push_back({"Test PACS", orthanc_->server()});
    s.storagePort = orthanc_->ourPort();
    s.storeFolder = store_.path();
    s.timeoutSeconds = 10;
    return s;
  }

 private slots:
  void initTestCase() {
    if (!test::OrthancServer::installed()) QFAIL("Orthanc is not installed (Debian package orthanc)");
    orthanc_ = std::make_unique<test::OrthancServer>();
    QVERIFY2(orthanc_->start(), "Orthanc did not start");
    pacs::StoreResult sent;
    std::string error;
    QVERIFY2(pacs::PacsClient(orthanc_->server(), {}).store(filesUnder(kMrSeries), &sent, &error), error.c_str());
    QCOMPARE(sent.sent, 20);
  }

  void serversDialogTestsTheServer() {
    PacsModel model(settings());
    PacsServersDialog dialog(&model);
    QCOMPARE(dialog.table()->rowCount(), 1);
    dialog.table()->selectRow(0);
    dialog.testSelected();
    QTRY_VERIFY_WITH_TIMEOUT(dialog.statusLabel()->text().contains("answers"), 10000);
    // A wrong port: the answer says what failed.
    dialog.table()->item(0, 3)->setText(QString::number(test::freePort()));
    dialog.testSelected();
    QTRY_VERIFY_WITH_TIMEOUT(dialog.statusLabel()->text().contains("nothing listens"), 10000);
    // An AE title too long is refused before any network call.
    dialog.table()->item(0, 1)->setText("A_TITLE_FAR_TOO_LONG");
    dialog.testSelected();
    QVERIFY2(dialog.statusLabel()->text().contains("16"), qPrintable(dialog.statusLabel()->text()));
  }

  void searchExpandRetrieveOpen() {
    auto model = std::make_unique<PacsModel>(settings());
    PacsPanel panel(model.get());
    panel.resize(560, 900);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));

    panel.field("patient-id")->setText("123565");
    QSignalSpy found(model.get(), &PacsModel::studiesFound);
    QTest::mouseClick(panel.searchButton(), Qt::LeftButton);
    QVERIFY(found.wait(10000));
    QCOMPARE(found.at(0).at(0).toString(), QString());
    QCOMPARE(panel.results()->topLevelItemCount(), 1);
    QTreeWidgetItem* study = panel.results()->topLevelItem(0);
    QCOMPARE(study->text(1), QString("123565"));
    QCOMPARE(study->text(2), QString("2001-03-16"));
    study->setExpanded(true);
    QTRY_COMPARE_WITH_TIMEOUT(study->childCount(), 1, 10000);
    QCOMPARE(study->child(0)->text(3), QString("MR"));
    QCOMPARE(study->child(0)->text(5), QString("20"));

    // A search that matches nothing says so.
    panel.field("patient-id")->setText("nobody");
    QTest::mouseClick(panel.searchButton(), Qt::LeftButton);
    QVERIFY(found.wait(10000));
    QCOMPARE(panel.results()->topLevelItemCount(), 0);
    QVERIFY2(panel.statusLabel()->text().contains("0"), qPrintable(panel.statusLabel()->text()));
    panel.field("patient-id")->clear();
    panel.search();
    QVERIFY(found.wait(10000));
    QCOMPARE(panel.results()->topLevelItemCount(), 1);

    for (int method : {0, 1}) {  // C-GET, then C-MOVE of the same study
      panel.results()->setCurrentItem(panel.results()->topLevelItem(0));
      panel.methodCombo()->setCurrentIndex(method);
      QSignalSpy finished(model.get(), &PacsModel::retrieveFinished);
      QSignalSpy progress(model.get(), &PacsModel::retrieveProgress);
      QVERIFY(panel.retrieveButton()->isEnabled());
      QTest::mouseClick(panel.retrieveButton(), Qt::LeftButton);
      QVERIFY(panel.cancelButton()->isEnabled());
      QVERIFY(finished.wait(30000));
      QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
      QVERIFY(progress.count() >= 1);
      QCOMPARE(progress.last().at(0).toInt(), 20);
      QCOMPARE(panel.stored()->topLevelItemCount(), 1);
      QTreeWidgetItem* stored = panel.stored()->topLevelItem(0);
      QCOMPARE(stored->childCount(), 1);
      QCOMPARE(stored->child(0)->text(3), QString("20"));
      QCOMPARE(stored->child(0)->text(4), QString("complete"));
    }
    const QString shots = qEnvironmentVariable("FIVRS_TEST_SCREENSHOTS", QDir::tempPath());
    panel.grab().save(shots + "/pacs_panel.png");

    // Open a series: its folder, which loads with the same voxels as the original files.
    QSignalSpy open(&panel, &PacsPanel::openSeriesRequested);
    panel.stored()->setCurrentItem(panel.stored()->topLevelItem(0)->child(0));
    QTest::mouseClick(panel.openButton(), Qt::LeftButton);
    QCOMPARE(open.count(), 1);
    QCOMPARE(voxelHash(open.at(0).at(0).toString().toStdString()), voxelHash(kMrSeries));
    QSignalSpy openStudy(&panel, &PacsPanel::openStudyRequested);
    panel.stored()->setCurrentItem(panel.stored()->topLevelItem(0));
    QTest::mouseClick(panel.openButton(), Qt::LeftButton);
    QCOMPARE(openStudy.count(), 1);
    QCOMPARE(voxelHash(openStudy.at(0).at(0).toString().toStdString()), voxelHash(kMrSeries));

    // Across a restart the store still lists it.
    panel.hide();
    model.reset();
    PacsModel again(settings());
    const auto list = again.storedSeries();
    QCOMPARE(list.size(), std::size_t(1));
    QCOMPARE(list[0].files, 20);
    QVERIFY(list[0].source.find("pacs TESTPACS@127.0.0.1") == 0);
  }

  void pushesAreListedAndDeleteRemovesThem() {
    PacsSettings s = settings();
    s.receivePushes = true;
    s.storagePort = test::freePort();
    PacsModel model(s);
    QVERIFY(model.receiving());
    QSignalSpy pushed(&model, &PacsModel::pushReceived);
    pacs::StoreResult sent;
    std::string error;
    QVERIFY2(pacs::PacsClient({"FIVRS", "127.0.0.1", static_cast<uint16_t>(s.storagePort)}, {}).store(filesUnder(kMrSeries), &sent, &error),
             error.c_str());
    QCOMPARE(sent.sent, 20);
    QVERIFY(pushed.wait(10000));
    QVERIFY2(pushed.at(0).at(0).toString().contains("20 file"), qPrintable(pushed.at(0).at(0).toString()));
    const auto list = model.storedSeries();
    QCOMPARE(list.size(), std::size_t(1));
    QCOMPARE(list[0].source, std::string("push"));
    QVERIFY(list[0].owned);
    const std::string folder = list[0].folder;
    QVERIFY(fs::exists(folder));

    QString why;
    QVERIFY2(model.removeStudy(QString::fromStdString(list[0].studyUid), &why), qPrintable(why));
    QVERIFY(model.storedSeries().empty());
    QVERIFY(!fs::exists(folder));

    // A series opened from files is listed where it is, not copied, and deleting it keeps them.
    QSignalSpy listed(&model, &PacsModel::storeChanged);
    model.recordImport(QString::fromStdString(kMrSeries));
    QVERIFY(listed.wait(10000));
    const auto imported = model.storedSeries();
    QCOMPARE(imported.size(), std::size_t(1));
    QCOMPARE(imported[0].source, std::string("import"));
    QVERIFY(!imported[0].owned);
    QCOMPARE(imported[0].files, 20);
    QVERIFY2(model.removeStudy(QString::fromStdString(imported[0].studyUid), &why), qPrintable(why));
    QCOMPARE(filesUnder(kMrSeries).size(), std::size_t(20));
    // Folders inside the store are its own: never re-listed as imports (refused at once, no scan).
    QVERIFY(fs::create_directories(s.effectiveStoreFolder().toStdString() + "/copy"));
    for (const std::string& f : filesUnder(kMrSeries))
      fs::copy_file(f, s.effectiveStoreFolder().toStdString() + "/copy/" + fs::path(f).filename().string());
    model.recordImport(s.effectiveStoreFolder() + "/copy");
    QVERIFY(!model.busy());
    QVERIFY(model.storedSeries().empty());

    // The same port again is refused with the port named.
    PacsModel second(s);
    QVERIFY(!second.receiving());
    QString error2;
    QVERIFY(!second.startReceiving(&error2));
    QVERIFY2(error2.contains(QString::number(s.storagePort)), qPrintable(error2));
  }
};

int main(int argc, char** argv) {
  QTemporaryDir home;  // settings and application data of the test only
  qputenv("XDG_CONFIG_HOME", (home.path() + "/config").toLocal8Bit());
  qputenv("XDG_DATA_HOME", (home.path() + "/data").toLocal8Bit());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FIVRS-tests");
  QApplication::setApplicationName("TestPacsPanel");
  TestPacsPanel test;
  return QTest::qExec(&test, argc, argv);
}
#include "test_pacs_panel.moc"
