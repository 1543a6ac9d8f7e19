// The Session dock as a user drives it: the form becomes the session's options (an anatomy that
// is not one file is handed over as a .seg.nrrd), incomplete forms say what is missing, Start
// launches fivrs-session and the live status and log fill in, Stop ends it.
#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

#include "app/SessionDock.h"
#include "app/SessionSupervisor.h"
#include "model/Document.h"
#include "io/DataSource.h"
#include "support/GuiTestMain.h"
#include "support/SyntheticDataset.h"

using namespace fivrs;

class TestSessionDock : public QObject {
  Q_OBJECT
 private slots:
  void formBecomesOptions() {
    Document doc;
    SessionSupervisor supervisor;
    SessionDock dock(&doc, &supervisor);
    QString error;
    QVERIFY(!dock.options(&error));
    QVERIFY(error.contains("segmented anatomy"));

    doc.setActiveIndex(doc.addDataset(test::makeBoxesDataset()));
    QVERIFY(!dock.options(&error));
    QVERIFY2(error.contains("pseudonym"), qPrintable(error));
    dock.participant()->setText("p03");
    dock.output()->setCurrentIndex(dock.output()->findData("hmd"));
    QTemporaryDir dir;
    dock.recordFolder()->setText(dir.filePath("rec"));
    const auto o = dock.options(&error);
    QVERIFY2(o, qPrintable(error));
    QCOMPARE(o->participant, QString("p03"));
    QVERIFY(o->output == session::Output::Hmd);
    QCOMPARE(o->recordFolder, dir.filePath("rec"));
    QCOMPARE(o->profilePath, QString("vive-pro"));
    QCOMPARE(o->camerasHz, 0.0);
    QVERIFY(!dock.cameraCompression()->isEnabled());  // only with the cameras recorded
    dock.recordCameras()->setChecked(true);
    QVERIFY(dock.cameraCompression()->isEnabled());
    dock.cameraCompression()->setCurrentIndex(dock.cameraCompression()->findData("deflate"));
    const auto withCameras = dock.options(&error);
    QVERIFY2(withCameras, qPrintable(error));
    QCOMPARE(withCameras->camerasHz, 10.0);
    QVERIFY(withCameras->cameraCompression == recording::CameraCompression::Deflate);
    QVERIFY(withCameras->toArguments().join(' ').contains("--camera-compression deflate"));
    // Built in memory: handed over as a Slicer segmentation that loads with the same segments.
    QVERIFY(o->anatomy.endsWith(".seg.nrrd"));
    const LoadResult back = loadDataSource(o->anatomy.toStdString());
    QVERIFY2(back.ok(), back.error.c_str());
    QCOMPARE(back.datasets.front()->segmentation->segments().size(), std::size_t(2));
  }

  void startsWatchesAndStops() {
    Document doc;
    const LoadResult demo = loadDataSource("demo:temporal-bone");
    QVERIFY(demo.ok());
    doc.setActiveIndex(doc.addDataset(demo.datasets.front()));
    SessionSupervisor supervisor;
    supervisor.setExecutable(FIVRS_SESSION_BIN);
    SessionDock dock(&doc, &supervisor);
    dock.participant()->setText("p04");
    QTemporaryDir dir;
    dock.recordFolder()->setText(dir.filePath("rec"));
    QString error;
    const auto o = dock.options(&error);
    QVERIFY(o);
    QCOMPARE(o->anatomy, QString("demo:temporal-bone"));  // one source: passed as it is
    QVERIFY(dock.startButton()->isEnabled());
    QVERIFY(!dock.stopButton()->isEnabled());
    dock.startButton()->click();
    QTRY_VERIFY2_WITH_TIMEOUT(dock.stateLabel()->text() == SessionSupervisor::stateText(SessionSupervisor::State::Running),
                              qPrintable(dock.log()->toPlainText()), 60000);
    QVERIFY(!dock.startButton()->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(dock.statusLabel()->text().contains("recording:"), 20000);
    QVERIFY(dock.statusLabel()->text().contains("frames/s"));
    QVERIFY(dock.log()->toPlainText().contains("Session connected"));
    // Choosing a burr while it runs mounts it in the session.
    const int diamond2 = dock.burr()->findData("2:diamond");
    QVERIFY(diamond2 >= 0);
    dock.burr()->setCurrentIndex(diamond2);
    emit dock.burr()->activated(diamond2);
    QTRY_VERIFY2_WITH_TIMEOUT(dock.statusLabel()->text().contains("2 mm diamond"),
                              qPrintable(dock.statusLabel()->text() + "\n" + dock.log()->toPlainText()), 10000);
    dock.stopButton()->click();
    QTRY_COMPARE_WITH_TIMEOUT(dock.stateLabel()->text(), SessionSupervisor::stateText(SessionSupervisor::State::Ended), 20000);
    QVERIFY(dock.startButton()->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(dock.log()->toPlainText().contains("1 of 1 file(s) readable"), 10000);
  }
};

FIVRS_GUI_TEST_MAIN(TestSessionDock)
#include "test_session_dock.moc"
