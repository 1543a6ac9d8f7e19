// The Recordings dock in the workstation window (Xvfb): a recorded session opens as its own data
// set, plays, scrubs and seeks from the events and the force plot with the occupancy exactly as
// removedMaskAt computes it, shows the drill only while the replay is the shown data set, picks
// among sessions, asks for a missing anatomy, and turns bad input into one message with the path.
#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QTemporaryDir>
#include <QtTest>

#include "ReplayFixtures.h"
#include "app/ForcePlot.h"
#include "app/drilling/DrillSession.h"
#include "app/MainWindow.h"
#include "app/RecordingsDock.h"
#include "app/ReplayModel.h"
#include "model/Document.h"
#include "io/replay/ReplayCarving.h"
#include "support/GuiTestMain.h"
#include "widgets/View3DWidget.h"

using namespace fivrs;

namespace {

// The workstation with its Recordings dock brought to the front.
struct Workstation {
  MainWindow window;
  RecordingsDock* dock = nullptr;
  Workstation() {
    dock = window.recordingsDock();
    window.resize(1280, 1000);
    window.show();
    window.dock("dock-recordings")->raise();
  }
};

bool occupancyIsAt(const ReplayModel& m, const Dataset& anatomy, double t) {
  const auto want = drilledAnatomy(anatomy, recording::removedMaskAt(m.recording(), anatomy.geometry(), t));
  return want->occupancy->bytes() == m.dataset()->occupancy->bytes();
}

}  // namespace

class TestRecordingsDock : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  std::shared_ptr<Dataset> anatomy_, lonelyAnatomy_;
  QString rec_, two_, lonely_;
  QString path(const QString& name) const { return dir_.filePath(name); }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    anatomy_ = test::writeBlockAnatomy(path("block.seg.nrrd").toStdString());
    rec_ = path("rec");
    test::RecordOptions o;
    o.folder = rec_.toStdString();
    o.sessionId = "trainee-a";
    test::recordSession(*anatomy_, o);
    two_ = path("two");
    o.folder = two_.toStdString();
    o.batchSeconds = 0;  // one file each
    for (const char* id : {"s1", "s2"}) {
      o.sessionId = id;
      test::recordSession(*anatomy_, o);
    }
    // Recorded on an anatomy that lies nowhere near the recording (nor in the current folder).
    QVERIFY(QDir().mkpath(path("elsewhere")));
    lonelyAnatomy_ = test::writeBlockAnatomy(path("elsewhere/lonely-block.seg.nrrd").toStdString());
    lonely_ = path("a/b/lonely");
    o.folder = lonely_.toStdString();
    o.sessionId = "lonely";
    test::recordSession(*lonelyAnatomy_, o);
  }

  void opensPlaysScrubsAndShowsTheDrill() {
    Workstation w;
    QVERIFY(QTest::qWaitForWindowExposed(&w.window));
    RecordingsDock* dock = w.dock;
    Document* doc = w.window.document();
    View3DWidget* view = w.window.view3D();
    QVERIFY(!dock->playButton()->isEnabled());
    QVERIFY2(dock->openRecording(rec_), qPrintable(dock->lastError()));
    ReplayModel* m = dock->model();
    QCOMPARE(doc->datasetCount(), 1);
    QCOMPARE(doc->activeDataset(), m->dataset());
    QCOMPARE(QString::fromStdString(m->dataset()->name), QString("block (replay trainee-a)"));
    for (const char* text : {"trainee-a", "P07", "block.seg.nrrd", "0:04.5"})
      QVERIFY2(dock->infoLabel()->text().contains(text), qPrintable(dock->infoLabel()->text()));
    QCOMPARE(dock->eventList()->count(), int(m->recording().events.size()));
    QVERIFY(dock->eventList()->count() >= 4);
    QVERIFY(dock->forcePlot()->pointCount() > 100);
    QCOMPARE(dock->timeline()->maximum(), 4500);
    QVERIFY(view->drillVisible());  // at 0 s, where the burr was

    // Play at 4x a little, pause.
    QSignalSpy carved(doc, &Document::voxelsChanged);
    dock->speedCombo()->setCurrentIndex(dock->speedCombo()->findData(4.0));
    QCOMPARE(m->speed(), 4.0);
    QTest::mouseClick(dock->playButton(), Qt::LeftButton);
    QVERIFY(m->playing());
    QCOMPARE(dock->playButton()->text(), QString("Pause"));
    QTest::qWait(400);
    QTest::mouseClick(dock->playButton(), Qt::LeftButton);
    QVERIFY(!m->playing());
    const double played = m->time();
    QVERIFY2(played > 0.5, qPrintable(QString::number(played)));
    QVERIFY(carved.count() > 0);
    QVERIFY(occupancyIsAt(*m, *anatomy_, played));
    QCOMPARE(dock->timeline()->value(), int(std::lround(played * 1000)));
    QVERIFY(view->drillVisible());

    // Scrub: to the end, back to 2 s (before the undo).
    dock->timeline()->setValue(4500);
    QCOMPARE(m->time(), m->duration());
    QVERIFY(occupancyIsAt(*m, *anatomy_, m->duration()));
    dock->timeline()->setValue(2000);
    QCOMPARE(m->time(), 2.0);
    QVERIFY(occupancyIsAt(*m, *anatomy_, 2.0));
    QVERIFY2(dock->timeLabel()->text().startsWith("0:02.0"), qPrintable(dock->timeLabel()->text()));

    // An event seeks to its time; so does a click in the middle of the force plot.
    QListWidget* events = dock->eventList();
    QListWidgetItem* item = events->item(events->count() - 2);
    QTest::mouseClick(events->viewport(), Qt::LeftButton, {}, events->visualItemRect(item).center());
    QCOMPARE(m->time(), item->data(Qt::UserRole).toDouble());
    ForcePlot* plot = dock->forcePlot();
    QTest::mouseClick(plot->viewport(), Qt::LeftButton, {}, plot->mapFromScene(plot->chart()->plotArea().center()));
    QVERIFY2(std::abs(m->time() - m->duration() / 2) < 0.5, qPrintable(QString::number(m->time())));
    QCOMPARE(plot->cursorTime(), m->time());

    // Another data set shown: no replay drill; back: there again.
    doc->addDataset(test::makeBlock(5.0, 0.25));
    QVERIFY(!view->drillVisible());
    const int beforeOther = carved.count();
    m->setTime(1.0);
    QCOMPARE(carved.count(), beforeOther);  // not the shown data set: nothing to redraw
    doc->setActiveIndex(0);
    QVERIFY(view->drillVisible());
    QVERIFY(occupancyIsAt(*m, *anatomy_, 1.0));

    // Near the nerve: the warning shows in the 3D view. The screenshot for a person to look at.
    double warnAt = -1;
    for (const auto& e : m->recording().events)
      if (e.kind == "warning_enter") warnAt = e.time + 0.05;
    QVERIFY(warnAt > 0);
    QSignalSpy warning(dock, &RecordingsDock::warningChanged);
    m->setTime(warnAt);
    QCOMPARE(warning.count(), 1);
    QVERIFY(warning.first().first().toString().contains("Facial nerve"));
    QVERIFY2(view->overlayText().contains("Facial nerve"), qPrintable(view->overlayText()));
    QVERIFY(dock->stateLabel()->text().contains("near Facial nerve"));
    QTRY_VERIFY_WITH_TIMEOUT(!view->grabRendered().isNull(), 20000);
    QTest::qWait(200);
    const QString shot = qEnvironmentVariable("FIVRS_RECORDINGS_SCREENSHOT", "/tmp/recordings_dock.png");
    QVERIFY(w.window.grab().save(shot));

    // Closing the replayed data set ends the replay.
    doc->closeDataset(0);
    QVERIFY(!m->hasRecording());
    QVERIFY(!view->drillVisible());
    QVERIFY(view->overlayText().isEmpty());
    QCOMPARE(warning.last().first().toString(), QString());
    QVERIFY(!dock->timeline()->isEnabled());
  }

  void showsTheRemovedVolumeAtTheReplayTime() {
    Workstation w;
    QVERIFY(QTest::qWaitForWindowExposed(&w.window));
    RecordingsDock* dock = w.dock;
    Document* doc = w.window.document();
    QVERIFY(!dock->removedVolumeButton()->isEnabled());
    QVERIFY(!dock->showRemovedVolume());
    QVERIFY2(dock->openRecording(rec_), qPrintable(dock->lastError()));
    QVERIFY(dock->removedVolumeButton()->isEnabled());
    dock->timeline()->setValue(4500);
    QTest::mouseClick(dock->removedVolumeButton(), Qt::LeftButton);
    QCOMPARE(doc->datasetCount(), 2);
    const auto view = doc->activeDataset();
    QVERIFY(QString::fromStdString(view->name).contains("removed volume at 4.5 s"));
    // The removed labels hold exactly the voxels the replay removed by then.
    const auto removed = recording::removedMaskAt(dock->model()->recording(), anatomy_->geometry(), 4.5);
    const auto counts = view->segmentation->voxelCounts();
    std::size_t n = 0;
    for (uint8_t r : removed) n += r != 0;
    QVERIFY(n > 0);
    QCOMPARE(counts[0] + counts[1], n);  // Bone (removed), Facial nerve (removed)
    QVERIFY(QString::fromStdString(view->segmentation->segments()[3].name) == "Intact anatomy");
  }

  void choosesAmongSessions() {
    Workstation w;
    RecordingsDock* dock = w.dock;
    QStringList offered;
    dock->setSessionChooser([&](const QString&, const QStringList& sessions) {
      offered = sessions;
      return QString("s2");
    });
    QVERIFY2(dock->openRecording(two_), qPrintable(dock->lastError()));
    QCOMPARE(offered, (QStringList{"s1", "s2"}));
    QCOMPARE(dock->model()->recording().meta.sessionId, std::string("s2"));
    // Cancelled: nothing changes, no error.
    dock->setSessionChooser([](const QString&, const QStringList&) { return QString(); });
    QVERIFY(!dock->openRecording(two_));
    QVERIFY(dock->lastError().isEmpty());
    QCOMPARE(dock->model()->recording().meta.sessionId, std::string("s2"));
    // One file names its session; the previous replay's data set is replaced, not piled up.
    QVERIFY2(dock->openRecording(QDir(two_).filePath("s1_0000.h5")), qPrintable(dock->lastError()));
    QCOMPARE(dock->model()->recording().meta.sessionId, std::string("s1"));
    QCOMPARE(w.window.document()->datasetCount(), 1);
  }

  void asksForAMissingAnatomy() {
    Workstation w;
    RecordingsDock* dock = w.dock;
    QString asked;
    dock->setAnatomyChooser([&](const QString& name, const QString&) {
      asked = name;
      return QString();
    });
    QVERIFY(!dock->openRecording(lonely_));
    QCOMPARE(asked, QString("lonely-block.seg.nrrd"));
    QVERIFY(dock->lastError().isEmpty());
    QCOMPARE(w.window.document()->datasetCount(), 0);
    // The wrong anatomy: refused with the path.
    const QString wrong = path("small.seg.nrrd");
    std::string error;
    QVERIFY(writeDataset(*test::makeBlock(5.0, 0.25), wrong.toStdString(), &error));
    dock->setAnatomyChooser([&](const QString&, const QString&) { return wrong; });
    QVERIFY(!dock->openRecording(lonely_));
    QVERIFY2(dock->lastError().contains("small.seg.nrrd"), qPrintable(dock->lastError()));
    // The right one.
    dock->setAnatomyChooser([&](const QString&, const QString&) { return path("elsewhere/lonely-block.seg.nrrd"); });
    QVERIFY2(dock->openRecording(lonely_), qPrintable(dock->lastError()));
    QCOMPARE(w.window.document()->datasetCount(), 1);
  }

  void usesTheAnatomyWhenItIsOpen() {
    Workstation w;
    w.window.document()->addDataset(lonelyAnatomy_);
    bool asked = false;
    w.dock->setAnatomyChooser([&](const QString&, const QString&) {
      asked = true;
      return QString();
    });
    QVERIFY2(w.dock->openRecording(lonely_), qPrintable(w.dock->lastError()));
    QVERIFY(!asked);
    QCOMPARE(w.window.document()->datasetCount(), 2);
    QCOMPARE(w.dock->model()->dataset()->image, lonelyAnatomy_->image);
    w.dock->model()->setTime(4.5);
    QVERIFY(!lonelyAnatomy_->occupancy);  // the open anatomy itself is never carved

    // Drilling the replay would take over its occupancy: refused, and says what to do; the
    // anatomy itself can be drilled.
    const auto replayed = w.dock->model()->dataset()->occupancy;
    w.window.document()->setActiveIndex(1);
    QCOMPARE(w.window.document()->activeDataset(), w.dock->model()->dataset());
    QString error;
    QVERIFY(!w.window.drillSession()->start(&error));
    QVERIFY2(error.contains("replay") && error.contains("Data panel"), qPrintable(error));
    QCOMPARE(w.dock->model()->dataset()->occupancy, replayed);
    w.window.document()->setActiveIndex(0);
    QVERIFY2(w.window.drillSession()->start(&error), qPrintable(error));
    w.window.drillSession()->stop();
  }

  void badInputIsOneClearMessage() {
    Workstation w;
    RecordingsDock* dock = w.dock;
    QVERIFY(QDir().mkpath(path("bad")));
    QFile broken(path("bad/broken.h5"));
    QVERIFY(broken.open(QIODevice::WriteOnly));
    broken.write("not an HDF5 file");
    broken.close();
    QVERIFY(!dock->openRecording(path("bad/broken.h5")));
    QVERIFY2(dock->lastError().contains("broken.h5"), qPrintable(dock->lastError()));
    QVERIFY(!dock->openRecording(path("nothing-here")));
    QVERIFY2(dock->lastError().contains("nothing-here"), qPrintable(dock->lastError()));
    QVERIFY(QDir().mkpath(path("empty")));
    QVERIFY(!dock->openRecording(path("empty")));
    QVERIFY2(dock->lastError().contains("empty"), qPrintable(dock->lastError()));
    QCOMPARE(w.window.document()->datasetCount(), 0);
    QVERIFY(!dock->model()->hasRecording());
  }
};

FIVRS_GUI_TEST_MAIN(TestRecordingsDock)
#include "test_recordings_dock.moc"
