// A live drilling session in the workstation (Xvfb): the haptic thread carves the displayed
// anatomy, the 3D view shows the drill and the warning, the Drill dock shows force and volume,
// and stopping leaves a drilled anatomy that can be saved.
#include <QCheckBox>
#include <QDir>
#include <QElapsedTimer>
#include <QDockWidget>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

#include "../sim/DrillFixtures.h"
#include "app/DrillDock.h"
#include "app/drilling/DrillSession.h"
#include "app/MetricsDock.h"
#include "app/MainWindow.h"
#include "model/Document.h"
#include "devices/InputMixer.h"
#include "devices/SimulatedHapticDevice.h"
#include "io/DataSource.h"
#include "io/DatasetWriter.h"
#include "io/recording/SessionReader.h"
#include "support/GuiTestMain.h"
#include "widgets/SliceView.h"
#include "widgets/View3DWidget.h"

using namespace fivrs;

class TestDrillSession : public QObject {
  Q_OBJECT
 private slots:
  void drillingCarvesTheViewsAndWarnsNearTheNerve() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    // A 10 mm bone block with a nerve bar 2.5 mm below its top face.
    auto block = test::makeBlock(10.0, 0.25, [](double x, double, double z) { return z >= 6.5 && z <= 7.0 && x >= 2; });
    window.document()->addDataset(block);
    DrillSession* session = window.drillSession();
    QSignalSpy carved(window.document(), &Document::voxelsChanged);
    QTemporaryDir recordings;
    session->setRecording(recordings.path(), "trainee-07");
    QString error;
    QVERIFY2(session->start(&error), qPrintable(error));
    QVERIFY(block->occupancy);

    // Down into the top face at x = y = 5 with the drill on: the mixer is the device.
    devices::InputMixer* mixer = session->mixer();
    mixer->setGoal(sim::Pose::fromTipAndAxis({5, 5, 12}, {0, 0, 1}));
    mixer->toggleDrill();
    for (int step = 0; step < 60; ++step) {
      const double z = std::max(9.5, 12.0 - 0.1 * step);
      mixer->setGoal(sim::Pose::fromTipAndAxis({5, 5, z}, {0, 0, 1}));
      QTest::qWait(50);
    }
    QTRY_VERIFY_WITH_TIMEOUT(session->state().removedVolumeMm3 > 1.0, 5000);
    // On: a GUI thread starved by a loaded machine stops the drill for a moment (stale input),
    // and it comes back on with the next fresh input.
    QTRY_VERIFY_WITH_TIMEOUT(session->state().drillOn, 5000);
    QVERIFY(carved.count() > 1);  // the whole box once at start, then the cut boxes
    std::size_t cut = 0;
    const uint8_t* occ = block->occupancy->data<uint8_t>();
    for (std::size_t v = 0; v < block->occupancy->voxelCount(); ++v) cut += occ[v] < 128;
    QVERIFY(cut > 0);
    QVERIFY(window.view3D()->drillVisible());
    QTRY_VERIFY_WITH_TIMEOUT(!session->warningText().isEmpty(), 5000);
    QVERIFY(session->warningText().contains("Facial nerve"));
    QCOMPARE(window.view3D()->overlayText(), session->warningText());
    QCOMPARE(window.sliceView(SliceOrientation::Coronal)->overlayText(), session->warningText());
    auto* dock = window.findChild<DrillDock*>();
    QVERIFY(dock);
    QVERIFY(dock->warningLabel()->isVisibleTo(dock));
    QVERIFY(!dock->removedLabel()->text().startsWith("0.0"));

    // Keyboard toggle off: no more removal.
    mixer->toggleDrill();
    QTRY_VERIFY_WITH_TIMEOUT(!session->state().drillOn, 2000);
    const double removed = session->state().removedVolumeMm3;
    QTest::qWait(200);
    session->drain();
    QCOMPARE(session->state().removedVolumeMm3, removed);

    // The drilled anatomy saves and reads back with the hole.
    QTemporaryDir dir;
    const std::string out = dir.filePath("drilled.seg.nrrd").toStdString();
    std::string writeError;
    QVERIFY2(writeDataset(*session->drilledDataset(), out, &writeError), writeError.c_str());
    const LoadResult back = loadDataSource(out);
    QVERIFY(back.ok());
    std::size_t holes = 0;
    const uint8_t* lab = back.datasets.front()->segmentation->layer(0).data<uint8_t>();
    for (std::size_t v = 0; v < block->occupancy->voxelCount(); ++v) holes += lab[v] == 0;
    QCOMPARE(holes, cut);

    window.view3D()->grabRendered().save(dir.filePath("drilling.png"));
    if (qEnvironmentVariableIsSet("FIVRS_KEEP_SCREENSHOT")) window.grab().save(qEnvironmentVariable("FIVRS_KEEP_SCREENSHOT"));
    session->stop();
    QVERIFY(!session->active());
    QVERIFY(!window.view3D()->drillVisible());

    // The session was recorded: its removals are the voxels the views lost.
    QVERIFY(!session->recordedFiles().isEmpty());
    const recording::Recording rec = recording::readRecording(recordings.path().toStdString());
    QCOMPARE(rec.meta.participant, std::string("trainee-07"));
    QCOMPARE(rec.removals.size(), cut);
    QVERIFY(!rec.drillPoses.empty());
    // ...and its metrics are in the Metrics dock.
    QCOMPARE(window.findChild<MetricsDock*>()->sessionCount(), 1);
  }

  void drillingHeatsTheBoneIrrigationCoolsItAndBothAreRecorded() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto block = test::makeBlock(12.0, 0.4);
    window.document()->addDataset(block);
    DrillSession* session = window.drillSession();
    QTemporaryDir recordings;
    session->setRecording(recordings.path(), "trainee-heat");
    QString error;
    QVERIFY2(session->start(&error), qPrintable(error));
    devices::InputMixer* mixer = session->mixer();
    auto* dock = window.findChild<DrillDock*>();
    QCheckBox* irrigation = nullptr;
    for (QCheckBox* box : dock->findChildren<QCheckBox*>())
      if (box->text().startsWith("Irrigation")) irrigation = box;
    QVERIFY(irrigation && !irrigation->isChecked());

    // Pressed 1.5 mm into the top face with the drill on (the goal follows the burr down), dry.
    mixer->setGoal(sim::Pose::fromTipAndAxis({6, 6, 14}, {0, 0, 1}));
    mixer->toggleDrill();
    auto pressFor = [&](int ms) {
      QElapsedTimer t;
      t.start();
      while (t.elapsed() < ms) {
        session->drain();
        const double z = std::min(14.0, session->state().burr.position[2] - 1.5);
        mixer->setGoal(sim::Pose::fromTipAndAxis({6, 6, std::max(3.0, z)}, {0, 0, 1}));
        QTest::qWait(20);
      }
    };
    pressFor(3000);
    session->drain();
    const float dry = session->state().burrTemperatureC;
    QVERIFY2(dry > 39.0f, qPrintable(QString("burr at %1 °C after 3 s dry").arg(dry)));
    QVERIFY(dock->findChildren<QLabel*>().size() > 0);

    // Irrigation on (what the I key asks for): the dock follows, the burr cools.
    mixer->setIrrigation(true);
    QVERIFY(irrigation->isChecked());
    pressFor(2500);
    QTRY_VERIFY_WITH_TIMEOUT(session->state().irrigation, 2000);
    const float wet = session->state().burrTemperatureC;
    QVERIFY2(wet < dry, qPrintable(QString("burr at %1 °C dry, %2 °C irrigated").arg(dry).arg(wet)));
    irrigation->setChecked(false);  // and the dock's box turns it off again
    QVERIFY(!session->irrigation());
    QTest::qWait(100);
    session->stop();

    const recording::Recording rec = recording::readRecording(recordings.path().toStdString());
    QCOMPARE(rec.temperature.time.size(), rec.drillPoses.size());
    float hottest = 0;
    for (float c : rec.temperature.burrC) hottest = std::max(hottest, c);
    QVERIFY(hottest >= dry);
    int on = 0, off = 0;
    for (const auto& e : rec.events) on += e.kind == "irrigation_on", off += e.kind == "irrigation_off";
    QCOMPARE(on, 1);
    QCOMPARE(off, 1);
    QVERIFY(std::count(rec.temperature.irrigation.begin(), rec.temperature.irrigation.end(), 1) > 100);
  }

  void theHapticDeviceFeelsTheWallAndItsLossStopsTheDrill() {
    MainWindow window;
    auto block = test::makeBlock(10.0, 0.25);
    window.document()->addDataset(block);
    DrillSession* session = window.drillSession();
    QString error;
    QVERIFY2(session->start(&error), qPrintable(error));
    devices::SimulatedHapticDevice stylus;
    session->mixer()->addDevice(&stylus);
    session->setHapticDevice(&stylus);
    // The stylus maps 1:1 into the anatomy: press 1 mm into the top face with the drill off.
    devices::HapticWorkspace identity;
    session->mixer()->setHapticWorkspace(identity);
    stylus.setStylusPose(sim::Pose::fromTipAndAxis({5, 5, 14}, {0, 0, 1}));
    QTest::qWait(100);
    stylus.setStylusPose(sim::Pose::fromTipAndAxis({5, 5, 11}, {0, 0, 1}));
    QTRY_VERIFY_WITH_TIMEOUT(stylus.lastForce()[2] > 0.3, 3000);  // pushed back up, out of the bone
    QCOMPARE(session->state().removedVolumeMm3, 0.0);
    // With the haptic device commanding, unplugging it stops the drill at once.
    session->mixer()->toggleDrill();
    QTRY_VERIFY_WITH_TIMEOUT(session->state().drillOn || session->state().removedVolumeMm3 > 0, 3000);
    stylus.unplug("cable pulled");
    QTRY_VERIFY_WITH_TIMEOUT(!session->state().drillOn, 1000);
    session->setHapticDevice(nullptr);
    session->mixer()->removeDevice(&stylus);
    session->stop();
  }

  void stalledInputStopsTheDrill() {
    // The devices are polled on the GUI thread; if it stops publishing (a hang), the haptic
    // thread must not keep drilling on the last command.
    MainWindow window;
    window.document()->addDataset(test::makeBlock(6.0, 0.25));
    DrillSession* session = window.drillSession();
    QString error;
    QVERIFY2(session->start(&error), qPrintable(error));
    session->mixer()->toggleDrill();
    QTRY_VERIFY_WITH_TIMEOUT(session->state().drillOn, 2000);
    session->mixer()->stop();  // nothing is published any more
    QTRY_VERIFY_WITH_TIMEOUT(!session->state().drillOn, 1500);
    session->stop();
  }

  void anImageThatIsNotACtCannotBeDrilled() {
    MainWindow window;
    auto plain = test::makeBlock(4.0, 0.5);
    plain->segmentation.reset();
    plain->image = std::make_shared<Volume>(plain->image->geometry(), ScalarType::Int16);  // all 0: no air, no bone
    window.document()->addDataset(plain);
    QString error;
    QVERIFY(!window.drillSession()->start(&error));
    QVERIFY2(error.contains("segmentation") && error.contains("Hounsfield"), qPrintable(error));
  }

  void aRealCtWithoutSegmentationIsDrilledAndSaysNoStructureIsKnown() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openPath(QString(FIVRS_SHARED_DATA_DIR) + "/slicer-segmentation/CTChest4.nrrd", &error), qPrintable(error));
    DrillSession* session = window.drillSession();
    QVERIFY2(session->start(&error), qPrintable(error));
    QVERIFY(!session->knowsCriticalStructures());
    auto* dock = window.findChild<DrillDock*>();
    QVERIFY(dock);
    if (QDockWidget* d = window.dock("dock-drill")) d->raise();
    QTRY_VERIFY(dock->noticeLabel()->isVisible());
    QVERIFY2(dock->noticeLabel()->text().contains("No critical structures are known"), qPrintable(dock->noticeLabel()->text()));
    const QString shots = qEnvironmentVariable("FIVRS_TEST_SCREENSHOTS", QDir::tempPath());
    dock->grab().save(shots + "/drill_dock_ct.png");
    session->stop();
    QVERIFY(!dock->noticeLabel()->isVisible());
  }
};

FIVRS_GUI_TEST_MAIN(TestDrillSession)
#include "test_drill_session.moc"
