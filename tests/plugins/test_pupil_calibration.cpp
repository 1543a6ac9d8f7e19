// Pupil Capture's headset calibration through the Pupil plugin, against the stand-in
// (pupil_standin.py), which checks hmd-eyes' sequence and payloads: start_plugin, should_start
// with the frame size and outlier threshold, one add_ref_data per target with both eyes'
// entries and time stamps in Pupil time (the stand-in's clock is 250 ms off the session's after
// T, so time stamps not converted with the measured offset would be 250 ms late), should_stop.
// Then what Pupil says (calibration.successful / .failed), a refusal, no Pupil at all, and
// Pupil lost in the middle.
#include <QtTest>

#include <cmath>
#include <memory>

#include "PupilStandIn.h"
#include "plugins/EyeTrackerLoader.h"

using namespace fivrs;
using namespace fivrs::eyetracking;
using namespace fivrs::pupiltest;

namespace {

struct Fixture {
  double mono0 = monotonicSeconds();
  SessionClock clock = [m = mono0] { return monotonicSeconds() - m; };
  std::unique_ptr<EyeTracker> tracker;

  bool connect(int port) {
    QString error;
    tracker = createEyeTracker(
        QStringLiteral("pupil://127.0.0.1:%1?timeout_ms=400&retry_s=0.3&data_timeout_s=0.4").arg(port), &error);
    if (!tracker) return qWarning("%s", qPrintable(error)), false;
    tracker->start(clock);
    QElapsedTimer t;
    t.start();
    while (tracker->status().state != TrackerState::Connected && t.elapsed() < 8000) QTest::qWait(10);
    return tracker->status().state == TrackerState::Connected;
  }

  // Target i's reference points: 12 frames at 60 Hz ending just before now, as the session
  // sends them when a target has been shown.
  void sendTarget(int i) {
    std::vector<CalibrationReference> refs;
    const double end = clock();
    for (int k = 0; k < 12; ++k) {
      CalibrationReference r;
      r.time = end - (12 - k) / 60.0;
      r.normX = 0.1 + 0.1 * i;
      r.normY = 0.9 - 0.1 * i;
      r.mm[0] = -20 + 5 * i;
      r.mm[1] = 10;
      r.mm[2] = 240;
      refs.push_back(r);
    }
    tracker->addCalibrationReferences(refs);
  }

  void runNineTargets() {
    for (int i = 0; i < 9; ++i) {
      QTest::qWait(220);  // not a wait for a result: the next target is shown after this one
      sendTarget(i);
    }
    tracker->stopCalibration();
  }

  CalibrationStatus calibration() const { return tracker->status().calibration; }
};

bool waitForCalibration(Fixture& f, CalibrationState state, int ms) {
  QElapsedTimer t;
  t.start();
  while (f.calibration().state != state && t.elapsed() < ms) QTest::qWait(10);
  return f.calibration().state == state;
}

}  // namespace

class TestPupilCalibration : public QObject {
  Q_OBJECT
 private slots:
  void headsetCalibrationAsHmdEyesSendsIt() {
    const int port = freePort();
    PupilStandIn standIn(port, {"--clock-error", "0.25"});
    QString error;
    QVERIFY2(standIn.start(&error), qPrintable(error));
    Fixture f;
    QVERIFY(f.connect(port));
    QVERIFY(f.tracker->calibrates());
    QCOMPARE(f.calibration().state, CalibrationState::None);
    CalibrationSetup setup;
    setup.frameWidth = 1250;
    setup.frameHeight = 1000;
    f.tracker->startCalibration(setup);
    QCOMPARE(f.calibration().state, CalibrationState::Running);
    f.runNineTargets();
    QVERIFY2(waitForCalibration(f, CalibrationState::Succeeded, 8000),
             qPrintable(QString::fromStdString(f.calibration().message) + " | " + standIn.lines("calibration ").join(" | ")));
    QCOMPARE(f.calibration().referencesSent, uint64_t(9 * 12 * 2));
    QVERIFY2(f.calibration().message.find("216 reference points") != std::string::npos, f.calibration().message.c_str());

    // The stand-in's verdict, and the order and content of what it received.
    QTRY_VERIFY_WITH_TIMEOUT(!standIn.lines("calibration ").isEmpty(), 2000);
    QCOMPARE(standIn.lines("calibration "), QStringList{"ok 9 216"});
    const QStringList notes = standIn.lines("notify ");
    QCOMPARE(notes.size(), 12);
    QCOMPARE(notes[0], QString("start_plugin refs 0 latency nan name HMD_Calibration"));
    // hmd-eyes' 35 px of 1000, scaled to the frame's larger side.
    QCOMPARE(notes[1], QString("calibration.should_start refs 0 latency nan frame [1250,1000] threshold 43.75"));
    for (int i = 2; i < 11; ++i) {
      const QStringList w = notes[i].split(' ');
      QCOMPARE(w.value(0), QString("calibration.add_ref_data"));
      QCOMPARE(w.value(2), QString("24"));  // 12 points, both eyes
      // In Pupil's clock: the newest point is 1/60 s old when sent (+ the trip), not 250 ms.
      const double latency = w.value(4).toDouble();
      QVERIFY2(latency > 0.0 && latency < 0.12, qPrintable(notes[i]));
    }
    QCOMPARE(notes[11], QString("calibration.should_stop refs 0 latency nan"));
    QCOMPARE(f.tracker->status().state, TrackerState::Connected);

    // Pupil's plugin name is an option (Pupil 2 and later: the 3D choreography).
    QString why;
    QVERIFY(createEyeTracker("pupil://127.0.0.1:1?calibration_plugin=HMD3DChoreographyPlugin", &why));
    QVERIFY(!createEyeTracker("pupil://127.0.0.1:1?calibration_plugin=rm%20-rf", &why));
    QVERIFY2(why.contains("not a plugin name"), qPrintable(why));
  }

  void pupilReportsAFailedFit() {
    const int port = freePort();
    PupilStandIn standIn(port, {"--calibration-result", "failed"});
    QString error;
    QVERIFY2(standIn.start(&error), qPrintable(error));
    Fixture f;
    QVERIFY(f.connect(port));
    f.tracker->startCalibration({});
    f.runNineTargets();
    QVERIFY2(waitForCalibration(f, CalibrationState::Failed, 8000),
             qPrintable(QString::fromStdString(f.calibration().message) + " | " + standIn.lines("calibration ").join(" | ")));
    const CalibrationStatus c = f.calibration();
    QCOMPARE(c.failure, CalibrationFailure::TrackerFailed);
    QVERIFY2(c.message.find("Not enough ref point or pupil data") != std::string::npos, c.message.c_str());
  }

  void aRefusalFailsTheCalibrationButNotTheConnection() {
    const int port = freePort();
    PupilStandIn standIn(port, {"--refuse", "calibration.should_start"});
    QString error;
    QVERIFY2(standIn.start(&error), qPrintable(error));
    Fixture f;
    QVERIFY(f.connect(port));
    f.tracker->startCalibration({});
    QVERIFY2(waitForCalibration(f, CalibrationState::Failed, 5000), f.calibration().message.c_str());
    const CalibrationStatus c = f.calibration();
    QCOMPARE(c.failure, CalibrationFailure::Refused);
    QVERIFY2(c.message.find("refused calibration.should_start") != std::string::npos &&
                 c.message.find("Notification could not be processed.") != std::string::npos,
             c.message.c_str());
    // The rest of that calibration is not sent; the connection stays.
    f.runNineTargets();
    QTest::qWait(300);  // asserts an absence: nothing more may arrive
    QCOMPARE(standIn.lines("notify ").size(), 2);
    QCOMPARE(f.tracker->status().state, TrackerState::Connected);
    QCOMPARE(f.calibration().state, CalibrationState::Failed);
  }

  void withoutPupilItFailsAtOnce() {
    Fixture f;
    QString error;
    f.tracker = createEyeTracker(QStringLiteral("pupil://127.0.0.1:%1").arg(freePort()), &error);
    QVERIFY(f.tracker);
    f.tracker->start(f.clock);
    f.tracker->startCalibration({});
    const CalibrationStatus c = f.calibration();
    QCOMPARE(c.state, CalibrationState::Failed);
    QCOMPARE(c.failure, CalibrationFailure::NotConnected);
    QVERIFY2(c.message.find("not connected to Pupil Capture") != std::string::npos, c.message.c_str());
  }

  void pupilLostInTheMiddle() {
    const int port = freePort();
    PupilStandIn standIn(port);
    QString error;
    QVERIFY2(standIn.start(&error), qPrintable(error));
    Fixture f;
    QVERIFY(f.connect(port));
    f.tracker->startCalibration({});
    f.sendTarget(0);
    QTRY_VERIFY_WITH_TIMEOUT(standIn.lines("notify ").size() == 3, 3000);
    standIn.kill();
    f.sendTarget(1);
    QVERIFY2(waitForCalibration(f, CalibrationState::Failed, 8000), f.calibration().message.c_str());
    QCOMPARE(f.calibration().failure, CalibrationFailure::NoAnswer);
  }

  void aStopAbandonsTheCalibration() {
    const int port = freePort();
    PupilStandIn standIn(port);
    QString error;
    QVERIFY2(standIn.start(&error), qPrintable(error));
    Fixture f;
    QVERIFY(f.connect(port));
    f.tracker->startCalibration({});
    QTRY_VERIFY_WITH_TIMEOUT(standIn.lines("notify ").size() == 2, 3000);
    f.tracker->stop();
    QCOMPARE(f.calibration().state, CalibrationState::None);
    f.tracker->start(f.clock);  // a new trial: nothing of the old calibration goes out
    f.sendTarget(0);
    f.tracker->stopCalibration();
    QTRY_VERIFY_WITH_TIMEOUT(f.tracker->status().state == TrackerState::Connected, 8000);
    QTest::qWait(300);  // asserts an absence
    QCOMPARE(standIn.lines("notify ").size(), 2);
  }
};

QTEST_GUILESS_MAIN(TestPupilCalibration)
#include "test_pupil_calibration.moc"
