// The eye tracker's calibration / validation sequence: FIVRS's timing and target layout, and the
// validation accuracy computed from gaze with known errors.
#include <QtTest>
#include <cmath>

#include "app/session/CalibrationSequence.h"

using fivrs::session::CalibrationSequence;

namespace {
fivrs::sim::GazeSample gaze(double t, double x, double y, double confidence = 0.95) {
  fivrs::sim::GazeSample g;
  g.time = t;
  g.normX = x;
  g.normY = y;
  g.confidence = confidence;
  return g;
}
}  // namespace

class TestCalibration : public QObject {
  Q_OBJECT
 private slots:
  void nineTargetsAtEightyPercent() {
    const auto t = CalibrationSequence::targets(0.8);
    QCOMPARE(int(t.size()), 9);
    QCOMPARE(t[0].x, 0.5);  // centre first
    QCOMPARE(t[0].y, 0.5);
    int corners = 0, edges = 0;
    for (const auto& p : t) {
      const bool xEdge = std::abs(p.x - 0.1) < 1e-12 || std::abs(p.x - 0.9) < 1e-12;
      const bool yEdge = std::abs(p.y - 0.1) < 1e-12 || std::abs(p.y - 0.9) < 1e-12;
      corners += xEdge && yEdge;
      edges += xEdge != yEdge;
    }
    QCOMPARE(corners, 4);
    QCOMPARE(edges, 4);
  }

  void timingIsCountdownThenTwoSecondsPerTarget() {
    CalibrationSequence c;
    QCOMPARE(c.phase(), CalibrationSequence::Phase::Idle);
    c.start(10.0, 60.0, 1.0);
    c.advance(12.0);
    QCOMPARE(c.phase(), CalibrationSequence::Phase::Countdown);
    QCOMPARE(c.secondsLeft(12.0), 3.0);
    QVERIFY(c.advance(15.1));
    QCOMPARE(c.phase(), CalibrationSequence::Phase::Target);
    QCOMPARE(c.targetIndex(), 0);
    QVERIFY(!c.advance(16.9));  // still the first target
    QVERIFY(c.advance(17.1));
    QCOMPARE(c.targetIndex(), 1);
    c.advance(15.0 + 9 * 2.0 - 0.01);
    QCOMPARE(c.targetIndex(), 8);
    QVERIFY(c.advance(15.0 + 9 * 2.0 + 0.01));
    QCOMPARE(c.phase(), CalibrationSequence::Phase::Done);
  }

  void accuracyIsTheMeanAngleToTheTargets() {
    CalibrationSequence c;
    const double fov = 60.0, aspect = 1.0;
    c.start(0.0, fov, aspect);
    // Gaze 0.05 to the right of every target (aspect 1, 60 deg): a known angle per target.
    double expected = 0;
    const auto targets = CalibrationSequence::targets(0.8);
    for (int i = 0; i < 9; ++i) {
      const double t0 = 5.0 + 2.0 * i;
      for (double t = t0; t < t0 + 2.0; t += 1.0 / 120) c.addGaze(gaze(t, targets[i].x + 0.05, targets[i].y));
      // Saccade samples far off in the settling time and a blink (low confidence) do not count.
      c.addGaze(gaze(t0 + 0.1, 0.0, 0.0));
      c.addGaze(gaze(t0 + 1.0, 1.0, 1.0, 0.1));
      expected += c.angleDeg(targets[i].x + 0.05, targets[i].y, targets[i].x, targets[i].y);
    }
    c.advance(30.0);
    const auto r = c.result();
    QCOMPARE(r.targetsMeasured, 9);
    QVERIFY(std::abs(r.meanErrorDeg - expected / 9) < 1e-9);
    // At the centre 0.05 of a 60 deg view is atan(0.1 * tan 30 deg) = 3.30 deg.
    QVERIFY(std::abs(r.perTargetDeg[0] - std::atan(0.1 * std::tan(30 * M_PI / 180)) * 180 / M_PI) < 1e-9);
    QVERIFY(r.maxErrorDeg >= r.meanErrorDeg);
  }

  // The calibration pass: each target's reference window is its settled time, and confident
  // pupil samples in it (not in the saccade, not blinks) say whether the eyes were seen there.
  void referenceWindowsAndConfidentPupils() {
    CalibrationSequence c;
    c.start(10.0, 60.0, 1.0);
    double from = 0, to = 0;
    c.referenceWindow(3, &from, &to);
    QCOMPARE(from, 10.0 + 5.0 + 3 * 2.0 + 0.5);
    QCOMPARE(to, 10.0 + 5.0 + 4 * 2.0);
    fivrs::sim::PupilSample p;
    p.confidence = 0.9;
    for (int i = 0; i < 9; ++i) {
      c.referenceWindow(i, &from, &to);
      const int n = i < 6 ? 40 : 10;  // the last three targets: eyes barely seen
      for (int k = 0; k < n; ++k) {
        p.time = from + k * (to - from) / n;
        c.addPupil(p);
      }
      p.time = from - 0.2;  // during the saccade: not counted
      c.addPupil(p);
    }
    p.confidence = 0.2;  // a blink: not counted
    c.referenceWindow(0, &from, &to);
    p.time = from + 0.1;
    c.addPupil(p);
    QCOMPARE(c.confidentPupilSamples(0), 40);
    QCOMPARE(c.confidentPupilSamples(8), 10);
    QCOMPARE(c.targetsWithConfidentPupils(30), 6);
    QCOMPARE(c.targetsWithConfidentPupils(10), 9);
    // A shorter countdown (the validation right after a calibration) moves every window.
    c.start(100.0, 60.0, 1.0, 2.0);
    c.referenceWindow(0, &from, &to);
    QCOMPARE(from, 102.5);
    QCOMPARE(c.targetsWithConfidentPupils(1), 0);
    c.advance(102.1);
    QCOMPARE(c.phase(), CalibrationSequence::Phase::Target);
    c.cancel();
    QCOMPARE(c.phase(), CalibrationSequence::Phase::Idle);
  }

  void targetsWithoutGazeAreNotMeasured() {
    CalibrationSequence c;
    c.start(0.0, 60.0, 1.5);
    for (double t = 5.6; t < 7.0; t += 0.01) c.addGaze(gaze(t, 0.5, 0.5));  // only the centre
    c.advance(30.0);
    const auto r = c.result();
    QCOMPARE(r.targetsMeasured, 1);
    QVERIFY(std::isnan(r.perTargetDeg[1]));
    QVERIFY(r.meanErrorDeg < 1e-9);
  }
};

QTEST_GUILESS_MAIN(TestCalibration)
#include "test_calibration.moc"
