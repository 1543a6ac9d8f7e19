// The Pupil Labs client (plugins/pupil, loaded through the plugin loader as a session loads it)
// against a stand-in Pupil Capture (pupil_standin.py) speaking the real protocol: time sync
// (the stand-in saw T, and gaze time stamps arrive on the session clock within a few ms although
// the stand-in's clock is 250 ms off after T), gaze and pupil samples (one per frame and one unit
// per eye), Pupil's own recording commands, reconnecting after the tracker process is killed
// and started again, no server at all (never blocks), a service that is not Pupil Remote.
#include <QtTest>

#include <chrono>
#include <cmath>
#include <memory>

#include "PupilStandIn.h"
#include "plugins/EyeTrackerLoader.h"

using namespace fivrs;
using namespace fivrs::eyetracking;
using namespace fivrs::pupiltest;

namespace {

// Short timeouts so that loss and retries are quick in a test.
std::unique_ptr<EyeTracker> makeTracker(int port, const QString& extra = {}) {
  QString error;
  auto t = createEyeTracker(
      QStringLiteral("pupil://127.0.0.1:%1?timeout_ms=400&retry_s=0.3&data_timeout_s=0.4%2").arg(port).arg(extra), &error);
  if (!t) qWarning("%s", qPrintable(error));
  return t;
}

// Polls the status until `state`, recording every state seen on the way.
bool waitForState(EyeTracker& t, TrackerState state, int ms, std::vector<TrackerState>* seen = nullptr) {
  QElapsedTimer timer;
  timer.start();
  for (;;) {
    const TrackerState now = t.status().state;
    if (seen && (seen->empty() || seen->back() != now)) seen->push_back(now);
    if (now == state) return true;
    if (timer.elapsed() > ms) return false;
    QTest::qWait(10);
  }
}

bool nearTarget(const sim::GazeSample& g) {
  const double targets[3][2] = {{0.3, 0.3}, {0.7, 0.6}, {0.5, 0.8}};
  for (const auto& t : targets)
    if (std::abs(g.normX - t[0]) < 0.01 && std::abs(g.normY - t[1]) < 0.01) return true;
  return false;
}

QString stateName(TrackerState s) { return QString::fromLatin1(trackerStateName(s)); }

}  // namespace

class TestPupilTracker : public QObject {
  Q_OBJECT
 private slots:
  void timeSyncAndSamples() {
    const int port = freePort();
    PupilStandIn standIn(port, {"--clock-error", "0.25"});
    QString error;
    QVERIFY2(standIn.start(&error), qPrintable(error));
    const double mono0 = monotonicSeconds();
    const SessionClock clock = [mono0] { return monotonicSeconds() - mono0; };
    auto tracker = makeTracker(port);
    QVERIFY(tracker);
    QCOMPARE(QString::fromStdString(tracker->describe()), QString("Pupil Capture at tcp://127.0.0.1:%1").arg(port));
    tracker->start(clock);
    QVERIFY2(waitForState(*tracker, TrackerState::Connected, 8000), tracker->status().message.c_str());
    // At least 100 gaze samples (120 Hz from the stand-in) before looking at them.
    QTRY_VERIFY_WITH_TIMEOUT(tracker->status().gazeSamples >= 100, 8000);
    sim::GazeBatch b;
    tracker->takeSamples(b);
    const double now = clock();
    const TrackerStatus st = tracker->status();
    QVERIFY2(st.message.find("connected to Pupil Capture") != std::string::npos, st.message.c_str());

    // The protocol: SUB_PORT, then T (the clock follows the session's), then t round trips.
    const QStringList commands = standIn.commands();
    QVERIFY2(commands.size() >= 3 && commands[0] == "SUB_PORT" && commands[1].startsWith("T ") && commands[2] == "t",
             qPrintable(commands.join(" | ")));
    // "T <session time> mono <when it took effect>": the stand-in's clock is then
    // T + (m - mono) + 0.25 at CLOCK_MONOTONIC m. A sample stamped at m must come out as
    // m - mono0: the measured offset must be T + 0.25 - (mono - mono0).
    const QStringList t = commands[1].split(' ');
    QCOMPARE(t.size(), 4);
    const double sentT = t[1].toDouble(), appliedAt = t[3].toDouble();
    const double trueOffset = sentT + 0.25 - (appliedAt - mono0);
    // The midpoint of a round trip is off by at most half of it: the error is bounded by the
    // round trip the offset came from, which must be short.
    const QString what = QString("offset %1 ms, true %2 ms, round trip %3 ms")
                             .arg(1e3 * st.clockOffsetS, 0, 'f', 3)
                             .arg(1e3 * trueOffset, 0, 'f', 3)
                             .arg(1e3 * st.roundTripS, 0, 'f', 3);
    qInfo("%s", qPrintable(what));
    QVERIFY2(st.roundTripS >= 0 && st.roundTripS < 0.01, qPrintable(what));
    QVERIFY2(std::abs(st.clockOffsetS - trueOffset) <= st.roundTripS / 2 + 0.001, qPrintable(what));
    QVERIFY(std::abs(st.clockOffsetS - 0.25) < 0.05);

    // Gaze at 120 Hz on the session clock, in order, where the script puts it.
    QVERIFY2(b.gaze.size() >= 100, qPrintable(QString::number(b.gaze.size())));
    std::size_t with3d = 0;
    for (std::size_t n = 0; n < b.gaze.size(); ++n) {
      const sim::GazeSample& g = b.gaze[n];
      if (n > 0) QVERIFY(g.time > b.gaze[n - 1].time);
      QVERIFY2(g.time <= now && g.time > now - 3.0, qPrintable(QString("gaze at %1, now %2").arg(g.time).arg(now)));
      QVERIFY2(nearTarget(g), qPrintable(QString("gaze at (%1, %2)").arg(g.normX).arg(g.normY)));
      QCOMPARE(g.confidence, 0.95);
      with3d += g.has3d;
    }
    QVERIFY2(now - b.gaze.back().time < 0.5, qPrintable(QString("last gaze %1 s old, %2 samples").arg(now - b.gaze.back().time).arg(b.gaze.size())));
    QVERIFY(with3d >= b.gaze.size() / 2 - 1 && with3d <= b.gaze.size() / 2 + 1);
    // Pupil: eye 0 sends 2D and 3D per frame (one sample in mm), eye 1 2D only (px).
    std::size_t eye0 = 0, eye1 = 0;
    for (const sim::PupilSample& p : b.pupil) {
      if (p.eye == 0) {
        ++eye0;
        QVERIFY(p.millimetres);
        QCOMPARE(p.diameter, 3.5);
      } else {
        ++eye1;
        QCOMPARE(p.eye, 1);
        QVERIFY(!p.millimetres);
        QCOMPARE(p.diameter, 45.0);
      }
    }
    QVERIFY2(eye0 + 3 >= b.gaze.size() && eye0 <= b.gaze.size() + 3, qPrintable(QString("%1 vs %2").arg(eye0).arg(b.gaze.size())));
    QVERIFY(eye1 + 3 >= b.gaze.size() && eye1 <= b.gaze.size() + 3);
    QVERIFY(st.gazeSamples >= b.gaze.size());
    QCOMPARE(st.rejected, uint64_t(0));
    QCOMPARE(st.connects, uint64_t(1));

    tracker->stop();
    QCOMPARE(tracker->status().state, TrackerState::Stopped);
  }

  void recordingCommands() {
    const int port = freePort();
    const double mono0 = monotonicSeconds();
    auto tracker = makeTracker(port);
    QVERIFY(tracker);
    tracker->start([mono0] { return monotonicSeconds() - mono0; });
    // Asked before Pupil Capture is there: sent once it is.
    tracker->startRecording("trial 1\nwith a line break");
    PupilStandIn standIn(port);
    QString error;
    QVERIFY2(standIn.start(&error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(standIn.saw("R"), 8000);
    QVERIFY2(standIn.commands().contains("R trial 1 with a line break"), qPrintable(standIn.commands().join(" | ")));
    QTRY_VERIFY_WITH_TIMEOUT(tracker->status().recording, 2000);
    tracker->stopRecording();
    QTRY_VERIFY_WITH_TIMEOUT(standIn.saw("r"), 3000);
    QTRY_VERIFY_WITH_TIMEOUT(!tracker->status().recording, 2000);
  }

  void reconnectsAfterTheTrackerComesBack() {
    const int port = freePort();
    auto standIn = std::make_unique<PupilStandIn>(port);
    QString error;
    QVERIFY2(standIn->start(&error), qPrintable(error));
    const double mono0 = monotonicSeconds();
    const SessionClock clock = [mono0] { return monotonicSeconds() - mono0; };
    auto tracker = makeTracker(port);
    QVERIFY(tracker);
    tracker->start(clock);
    std::vector<TrackerState> seen;
    QVERIFY(waitForState(*tracker, TrackerState::Connected, 8000, &seen));
    QTRY_VERIFY_WITH_TIMEOUT(tracker->status().gazeSamples > 50, 5000);

    // Pupil Capture dies: no data, no answer.
    standIn->kill();
    const double killedAt = clock();
    QVERIFY2(waitForState(*tracker, TrackerState::Reconnecting, 8000, &seen), tracker->status().message.c_str());
    const std::string lost = tracker->status().message;
    QVERIFY2(lost.find("lost Pupil Capture") != std::string::npos || lost.find("no answer") != std::string::npos, lost.c_str());
    sim::GazeBatch before;
    tracker->takeSamples(before);
    for (const sim::GazeSample& g : before.gaze) QVERIFY(g.time < killedAt + 0.05);
    const uint64_t countAtLoss = tracker->status().gazeSamples;
    // Nothing arrives while it is away: a wait that asserts an absence (no event to wait for).
    QTest::qWait(500);
    QCOMPARE(tracker->status().gazeSamples, countAtLoss);
    QVERIFY(tracker->status().state == TrackerState::Reconnecting);

    // ... and comes back on the same port (its data on another port, its clock new).
    standIn = std::make_unique<PupilStandIn>(port, QStringList{"--start-clock", "77"});
    QVERIFY2(standIn->start(&error), qPrintable(error));
    const double backAt = clock();
    QVERIFY2(waitForState(*tracker, TrackerState::Connected, 8000, &seen), tracker->status().message.c_str());
    // Synced again (its lines come a moment after its replies).
    QTRY_VERIFY_WITH_TIMEOUT(standIn->saw("SUB_PORT") && standIn->saw("T") && standIn->saw("t"), 3000);
    QTRY_VERIFY_WITH_TIMEOUT(tracker->status().gazeSamples > countAtLoss + 30, 5000);
    sim::GazeBatch after;
    tracker->takeSamples(after);
    QVERIFY(!after.gaze.empty());
    const double now = clock();
    for (const sim::GazeSample& g : after.gaze)
      QVERIFY2(g.time > backAt - 0.05 && g.time <= now, qPrintable(QString("%1 (back at %2)").arg(g.time).arg(backAt)));
    QCOMPARE(tracker->status().connects, uint64_t(2));

    QStringList names;
    for (TrackerState s : seen) names.append(stateName(s));
    QVERIFY2(names.join(' ').contains("connected reconnecting connected"), qPrintable(names.join(' ')));
  }

  void noServerNeverBlocks() {
    const int port = freePort();  // nobody listens
    auto tracker = makeTracker(port);
    QVERIFY(tracker);
    const double mono0 = monotonicSeconds();
    QElapsedTimer timer;
    timer.start();
    tracker->start([mono0] { return monotonicSeconds() - mono0; });
    QVERIFY(timer.elapsed() < 200);
    QCOMPARE(tracker->status().state, TrackerState::Connecting);
    // The first request times out (1 s) and says so; it stays connecting meanwhile.
    QTRY_VERIFY_WITH_TIMEOUT(tracker->status().message.find("no answer") != std::string::npos, 5000);
    const TrackerStatus st = tracker->status();
    QCOMPARE(st.state, TrackerState::Connecting);
    QVERIFY2(st.message.find("no answer") != std::string::npos &&
                 st.message.find("port " + std::to_string(port)) != std::string::npos,
             st.message.c_str());
    sim::GazeBatch b;
    tracker->takeSamples(b);
    QVERIFY(b.empty());
    QCOMPARE(st.gazeSamples, uint64_t(0));
    timer.restart();
    tracker->stop();
    QVERIFY2(timer.elapsed() < 500, qPrintable(QString::number(timer.elapsed())));
    QCOMPARE(tracker->status().state, TrackerState::Stopped);
    // Destroyed while waiting for a reply, without stop(): no hang either.
    auto other = makeTracker(port, "&timeout_ms=5000");
    other->start([mono0] { return monotonicSeconds() - mono0; });
    QTest::qWait(100);  // not a wait for a result: lets its first request go out before the reset
    timer.restart();
    other.reset();
    QVERIFY(timer.elapsed() < 500);
  }

  void aServiceThatIsNotPupilRemoteFails() {
    const int port = freePort();
    PupilStandIn standIn(port, {"--bad-sub-port"});
    QString error;
    QVERIFY2(standIn.start(&error), qPrintable(error));
    auto tracker = makeTracker(port);
    const double mono0 = monotonicSeconds();
    tracker->start([mono0] { return monotonicSeconds() - mono0; });
    QVERIFY(waitForState(*tracker, TrackerState::Failed, 8000));
    QVERIFY2(tracker->status().message.find("not a port number") != std::string::npos, tracker->status().message.c_str());
  }
};

QTEST_GUILESS_MAIN(TestPupilTracker)
#include "test_pupil_tracker.moc"
