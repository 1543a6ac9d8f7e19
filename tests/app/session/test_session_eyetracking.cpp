// fivrs-session with an eye tracker: a stand-in Pupil Capture (tests/plugins/pupil_standin.py,
// the real network protocol) streams gaze; the recording holds it on the session clock, the
// tracker's loss and return are noted, and the session runs on while the tracker is gone.
#include <QDir>
#include <QElapsedTimer>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "app/SessionSupervisor.h"
#include "app/session/ControlProtocol.h"
#include "io/recording/SessionReader.h"
#include "support/GuiTestMain.h"

namespace {

int freePort() {
  static int next = 51300 + int(QCoreApplication::applicationPid() % 400);
  return next += 3;
}

bool startStandIn(QProcess& p, int port) {
  p.setProcessChannelMode(QProcess::MergedChannels);
  p.start("/usr/bin/python3", {FIVRS_PUPIL_STANDIN, "--port", QString::number(port)});
  if (!p.waitForStarted(5000)) return false;
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < 10000) {
    if (p.waitForReadyRead(200) && p.readAll().contains("ready")) return true;
  }
  return false;
}

// Reads the session's output into `log` until it contains `line`, the session ends, or `ms` pass.
bool readUntil(QProcess& session, QByteArray& log, const char* line, int ms) {
  QElapsedTimer waited;
  waited.start();
  while (!log.contains(line) && session.state() == QProcess::Running && waited.elapsed() < ms) {
    session.waitForReadyRead(200);
    log += session.readAll();
  }
  return log.contains(line);
}

}  // namespace

class TestSessionEyeTracking : public QObject {
  Q_OBJECT
 private slots:
  void gazeIsRecordedOnTheSessionClockAcrossATrackerLoss() {
    QTemporaryDir dir;
    const int port = freePort();
    QProcess standIn;
    QVERIFY(startStandIn(standIn, port));
    QProcess session;
    session.setProcessChannelMode(QProcess::MergedChannels);
    session.start(FIVRS_SESSION_BIN, {"--anatomy", "demo:temporal-bone", "--duration", "14", "--record", dir.filePath("rec"),
                                      "--participant", "p09", "--eye-tracker", QString("pupil://127.0.0.1:%1").arg(port)});
    QVERIFY(session.waitForStarted(5000));
    // The tracker goes away only once the session has it: a session starts in a few seconds
    // here, in 10 to 20 s in the ASan build on two cores (it would miss the whole loss).
    QByteArray log;
    QVERIFY2(readUntil(session, log, "Eye tracker connected", 90000), log.constData());
    QTest::qWait(2000);  // the scenario, not a wait for a result: two seconds of gaze before the loss
    // The tracker goes away (the client declares it lost after about two seconds), stays away
    // four seconds in all, and comes back on the same port.
    standIn.kill();
    standIn.waitForFinished(3000);
    QElapsedTimer away;
    away.start();
    QVERIFY2(readUntil(session, log, "Eye tracker lost", 30000), log.constData());
    QCOMPARE(session.state(), QProcess::Running);  // the session runs on without it
    if (away.elapsed() < 4000) QTest::qWait(int(4000 - away.elapsed()));
    QProcess again;
    QVERIFY(startStandIn(again, port));
    const bool ended = session.waitForFinished(30000);
    log += session.readAll();
    QVERIFY2(ended, log.constData());
    QCOMPARE(session.exitCode(), 0);
    again.kill();
    again.waitForFinished(3000);
    QVERIFY2(log.contains("Eye tracker lost"), log.constData());

    const fivrs::recording::Recording rec = fivrs::recording::readRecording(dir.filePath("rec").toStdString());
    QVERIFY(rec.gaze.size() > 300);
    // On the session clock: from near its start to the end of the simulation's own data (the
    // drill poses), in order, with a gap where the tracker was away and samples after it.
    QVERIFY(!rec.drillPoses.empty());
    const double simEnd = rec.drillPoses.back().time;
    double last = -1, gap = 0;
    for (const auto& g : rec.gaze) {
      QVERIFY(g.time >= last);
      if (last >= 0) gap = std::max(gap, g.time - last);
      last = g.time;
    }
    QVERIFY2(rec.gaze.front().time < 3.0, qPrintable(QString::number(rec.gaze.front().time)));
    QVERIFY2(last > simEnd - 2.0 && last < simEnd + 0.5, qPrintable(QString("%1 vs %2").arg(last).arg(simEnd)));
    QVERIFY2(gap > 3.0, qPrintable(QString::number(gap)));
    QVERIFY(!rec.pupil.empty());
    int connected = 0, lost = 0;
    for (const auto& e : rec.events) {
      connected += e.kind == "eye_tracker_connected";
      lost += e.kind == "eye_tracker_lost";
    }
    // At least the loss the test caused and the return (a loaded machine may add a brief one).
    QVERIFY2(connected >= 2 && lost >= 1 && connected == lost + 1, qPrintable(QString("%1 %2").arg(connected).arg(lost)));
  }

  // What the Session dock shows comes from the heartbeat: the tracker's state and samples, the
  // calibration running (it starts on the first connection) and the calibrate command.
  void theWorkstationSeesTheTracker() {
    const int port = freePort();
    QProcess standIn;
    QVERIFY(startStandIn(standIn, port));
    fivrs::SessionSupervisor s;
    s.setExecutable(FIVRS_SESSION_BIN);
    fivrs::session::SessionOptions o;
    o.anatomy = "demo:temporal-bone";
    o.participant = "p10";
    o.eyeTracker = QString("pupil://127.0.0.1:%1").arg(port);
    QString error;
    QVERIFY2(s.start(o, &error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(s.status().eyeState == "connected" && s.status().eyeSamples > 50, 60000);
    QVERIFY(s.status().calibrating);
    QSignalSpy replies(&s, &fivrs::SessionSupervisor::commandReplied);
    const int id = s.sendCommand(fivrs::session::command::kCalibrate);
    QVERIFY(replies.wait(5000));
    QCOMPARE(replies[0][0].toInt(), id);
    QVERIFY(replies[0][1].toBool());
    s.stop();
    QTRY_COMPARE_WITH_TIMEOUT(s.state(), fivrs::SessionSupervisor::State::Ended, 20000);
    standIn.kill();
    standIn.waitForFinished(3000);
  }
};

FIVRS_GUI_TEST_MAIN(TestSessionEyeTracking)
#include "test_session_eyetracking.moc"
