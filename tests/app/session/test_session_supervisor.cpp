// fivrs-session as the workstation runs it: launched by SessionSupervisor, watched over the
// control socket, commanded, stopped; killed (a crash) and stopped with SIGSTOP (a hang), both
// detected within 2 s with the recording still readable; then started again.
#include <QDir>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <csignal>

#include "app/SessionSupervisor.h"
#include "app/session/ControlProtocol.h"
#include "io/recording/SessionReader.h"
#include "support/GuiTestMain.h"

using fivrs::SessionSupervisor;
using State = SessionSupervisor::State;

namespace {

fivrs::session::SessionOptions demoOptions(const QString& recordFolder) {
  fivrs::session::SessionOptions o;
  o.anatomy = "demo:temporal-bone";
  o.participant = "p01";
  o.recordFolder = recordFolder;
  return o;
}

bool waitFor(const std::function<bool()>& done, int ms) {
  QElapsedTimer t;
  t.start();
  while (!done() && t.elapsed() < ms) QTest::qWait(20);
  return done();
}

// Waits until the session is running and its recorder has written a first flush.
void waitRunningAndRecording(SessionSupervisor& s) {
  QVERIFY2(waitFor([&] { return s.state() == State::Running; }, 60000), qPrintable(SessionSupervisor::stateText(s.state())));
  QVERIFY(waitFor([&] { return s.status().recording && s.status().recordingBytes > 0 && s.status().hapticHz > 0; }, 20000));
}

}  // namespace

class TestSessionSupervisor : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY2(QFileInfo(FIVRS_SESSION_BIN).isExecutable(), FIVRS_SESSION_BIN);
  }

  void runsCommandsAndStopsCleanly() {
    QTemporaryDir dir;
    SessionSupervisor s;
    s.setExecutable(FIVRS_SESSION_BIN);
    QSignalSpy replies(&s, &SessionSupervisor::commandReplied);
    QString error;
    QVERIFY2(s.start(demoOptions(dir.filePath("rec")), &error), qPrintable(error));
    waitRunningAndRecording(s);
    // The haptic loop runs at its rate and the output renders.
    QVERIFY(waitFor([&] { return s.status().frames > 2 && s.status().frameHz > 0; }, 30000));
    QVERIFY2(s.status().hapticHz > 500, qPrintable(QString::number(s.status().hapticHz)));
    QCOMPARE(s.status().burr, QString("4 mm cutting"));

    const int burr = s.sendCommand(fivrs::session::command::kBurr, {{"burr_mm", 2.0}, {"burr_type", "diamond"}});
    QVERIFY(burr > 0);
    QVERIFY(waitFor([&] { return s.status().burr == "2 mm diamond"; }, 5000));
    const int bad = s.sendCommand(fivrs::session::command::kBurr, {{"burr_mm", 3.0}});
    QVERIFY(waitFor([&] { return replies.count() >= 2; }, 5000));
    QCOMPARE(replies[1][0].toInt(), bad);
    QVERIFY(!replies[1][1].toBool());  // 3 mm is no burr of the set

    s.sendCommand(fivrs::session::command::kStopRecording);
    QVERIFY(waitFor([&] { return !s.status().recording; }, 5000));
    const QStringList files = s.recordingFiles();
    QCOMPARE(files.size(), 1);

    QSignalSpy checked(&s, &SessionSupervisor::recordingChecked);
    s.stop();
    QVERIFY(waitFor([&] { return s.state() == State::Ended; }, 15000));
    QVERIFY(checked.count() == 1 || checked.wait(5000));
    QCOMPARE(checked[0][0].toInt(), 1);
    // Closed cleanly: the recording reads back whole, with the burr change in it.
    const fivrs::recording::Recording rec = fivrs::recording::readRecording(dir.filePath("rec").toStdString());
    QCOMPARE(rec.meta.participant, std::string("p01"));
    QVERIFY(rec.burrChanges.size() >= 1);
    // The view camera's pose, every presented frame, on the session clock with the rest.
    QVERIFY(rec.cameraPoses.size() >= 2);
    QVERIFY(rec.cameraPoses.back().time <= rec.endTime() + 1e-9);
    const auto& q = rec.cameraPoses.back().pose.rotation;
    QVERIFY(std::abs(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1.0) < 1e-6);
  }

  // A crash (SIGKILL) and a hang (SIGSTOP: no heartbeat, no exit) are both seen within 2 s, the
  // recording files still open, and the user can start again.
  void detectsAFailureWithinTwoSecondsAndRestarts_data() {
    QTest::addColumn<int>("signal");
    QTest::addColumn<State>("expected");
    QTest::newRow("crash") << int(SIGKILL) << State::Crashed;
    QTest::newRow("hang") << int(SIGSTOP) << State::Hung;  // then killed
  }
  void detectsAFailureWithinTwoSecondsAndRestarts() {
    QFETCH(int, signal);
    QFETCH(State, expected);
    QTemporaryDir dir;
    SessionSupervisor s;
    s.setExecutable(FIVRS_SESSION_BIN);
    s.setKillHungAfterMs(2500);
    QString error;
    QVERIFY2(s.start(demoOptions(dir.filePath("rec")), &error), qPrintable(error));
    waitRunningAndRecording(s);
    QSignalSpy checked(&s, &SessionSupervisor::recordingChecked);
    QElapsedTimer t;
    t.start();
    ::kill(pid_t(s.pid()), signal);
    QVERIFY(waitFor([&] { return s.state() == expected; }, 5000));
    QVERIFY2(t.elapsed() < 2000, qPrintable(QString::number(t.elapsed())));
    QVERIFY(waitFor([&] { return !s.running(); }, 8000));
    if (expected == State::Hung) QCOMPARE(s.state(), State::Killed);
    QVERIFY(checked.count() == 1 || checked.wait(5000));
    QCOMPARE(checked[0][0].toInt(), checked[0][1].toInt());  // every file readable
    QVERIFY(checked[0][1].toInt() >= 1);
    QVERIFY2(s.start(demoOptions(dir.filePath("rec2")), &error), qPrintable(error));
    QVERIFY(waitFor([&] { return s.state() == State::Running; }, 60000));
    s.stop();
    QVERIFY(waitFor([&] { return s.state() == State::Ended; }, 15000));
  }

  // A long stall (a slow frame on a software renderer) is reported but not killed: when the
  // session answers again it is running again.
  void aStallThatRecoversIsNotKilled() {
    QTemporaryDir dir;
    SessionSupervisor s;
    s.setExecutable(FIVRS_SESSION_BIN);
    s.setKillHungAfterMs(8000);
    QString error;
    QVERIFY2(s.start(demoOptions(dir.filePath("rec")), &error), qPrintable(error));
    waitRunningAndRecording(s);
    ::kill(pid_t(s.pid()), SIGSTOP);
    QVERIFY(waitFor([&] { return s.state() == State::Hung; }, 5000));
    ::kill(pid_t(s.pid()), SIGCONT);
    QVERIFY(waitFor([&] { return s.state() == State::Running; }, 5000));
    s.stop();
    QVERIFY(waitFor([&] { return s.state() == State::Ended; }, 15000));
  }

  void reportsASessionThatCannotStart() {
    SessionSupervisor s;
    s.setExecutable(FIVRS_SESSION_BIN);
    QSignalSpy log(&s, &SessionSupervisor::logged);
    auto o = demoOptions({});
    o.anatomy = "/no/such/scan.nrrd";
    QString error;
    QVERIFY(s.start(o, &error));
    QVERIFY(waitFor([&] { return !s.running(); }, 30000));
    QCOMPARE(s.state(), State::FailedToStart);
    bool said = false;
    for (const auto& l : log) said = said || l[0].toString().contains("/no/such/scan.nrrd");
    QVERIFY(said);  // the session's own error line reaches the dock's log
    SessionSupervisor missing;
    missing.setExecutable("/no/such/fivrs-session");
    QVERIFY(!missing.start(demoOptions({}), &error));
    QVERIFY(error.contains("fivrs-session"));
  }
};

FIVRS_GUI_TEST_MAIN(TestSessionSupervisor)
#include "test_session_supervisor.moc"
