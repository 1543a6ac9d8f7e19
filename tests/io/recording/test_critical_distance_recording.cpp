// /physics_data/continuous_data/critical_distance (CriticalDistanceWriter.h): one row per drill
// state across batch files, the structures named in `segments`, +inf where the simulation did not
// know the distance yet, and nothing but the group for an anatomy without critical segments.
// The temperature group beside it (TemperatureWriter.h): burr and structure temperatures and the
// irrigation flag, row for row.
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>

#include "RecordingTestUtil.h"
#include "SyntheticSession.h"
#include "io/recording/SessionReader.h"

using namespace fivrs;

namespace {

// A distance the test can predict from the time alone.
float distanceAt(double t) { return float(10.0 - t); }

rectest::SyntheticSession sessionWithDistances(double seconds, int knownFromTick) {
  rectest::SyntheticOptions o;
  o.seconds = seconds;
  rectest::SyntheticSession s = rectest::SyntheticSession::make(o);
  for (std::size_t n = 0; n < s.states.size(); ++n) {
    sim::DrillState& st = s.states[n];
    st.criticalDistanceCount = 1;
    st.criticalDistanceMm[0] =
        int(n) < knownFromTick ? std::numeric_limits<float>::infinity() : distanceAt(st.time);
  }
  return s;
}

}  // namespace

class TestCriticalDistanceRecording : public QObject {
  Q_OBJECT
 private slots:
  void everyStateHasItsRowAcrossBatchFiles() {
    QTemporaryDir dir;
    const auto session = sessionWithDistances(5.0, 20);
    recording::RecorderOptions options;
    options.folder = dir.path().toStdString();
    options.batchSeconds = 2.0;
    const auto r = rectest::recordSession(session, options);
    QVERIFY2(r.started && r.pushed, r.error.c_str());
    QCOMPARE(r.files.size(), std::size_t(3));

    const recording::Recording rec = recording::readRecording(dir.path().toStdString());
    const recording::CriticalDistanceSeries& cd = rec.criticalDistance;
    QCOMPARE(cd.segments, std::vector<std::string>{"Facial nerve"});  // SyntheticSession's critical one
    QCOMPARE(cd.time.size(), session.states.size());
    QCOMPARE(cd.time.size(), rec.drillPoses.size());
    QCOMPARE(cd.distanceMm.size(), cd.time.size());
    for (std::size_t n = 0; n < cd.time.size(); ++n) {
      QCOMPARE(cd.time[n], rec.drillPoses[n].time);
      if (n < 20) QVERIFY(std::isinf(cd.at(n, 0)));
      else QCOMPARE(cd.at(n, 0), distanceAt(cd.time[n]));
    }
  }

  void temperaturesAndIrrigationAreRecordedRowForRow() {
    QTemporaryDir dir;
    auto session = sessionWithDistances(3.0, 0);
    for (std::size_t n = 0; n < session.states.size(); ++n) {
      sim::DrillState& st = session.states[n];
      st.burrTemperatureC = float(37.0 + st.time);
      st.criticalTemperatureC[0] = float(40.0 + 2 * st.time);
      st.irrigation = (n / 500) % 2 == 1;
    }
    recording::RecorderOptions options;
    options.folder = dir.path().toStdString();
    options.batchSeconds = 2.0;
    const auto r = rectest::recordSession(session, options);
    QVERIFY2(r.started && r.pushed, r.error.c_str());
    const recording::Recording rec = recording::readRecording(dir.path().toStdString());
    QVERIFY(rec.warnings.empty());
    const recording::TemperatureSeries& t = rec.temperature;
    QCOMPARE(t.segments, std::vector<std::string>{"Facial nerve"});
    QCOMPARE(t.time.size(), session.states.size());
    QCOMPARE(t.burrC.size(), t.time.size());
    QCOMPARE(t.irrigation.size(), t.time.size());
    QCOMPARE(t.structureC.size(), t.time.size());
    for (std::size_t n = 0; n < t.time.size(); ++n) {
      QCOMPARE(t.time[n], rec.drillPoses[n].time);
      QCOMPARE(t.burrC[n], float(37.0 + t.time[n]));
      QCOMPARE(t.at(n, 0), float(40.0 + 2 * t.time[n]));
      QCOMPARE(int(t.irrigation[n]), int((n / 500) % 2));
    }
  }

  void anAnatomyWithoutCriticalSegmentsHasNoDistances() {
    QTemporaryDir dir;
    const auto session = sessionWithDistances(1.0, 0);
    recording::RecorderOptions options;
    options.folder = dir.path().toStdString();
    recording::RecordingMetadata meta = rectest::SyntheticSession::metadata();
    for (auto& s : meta.segments) s.critical = false;
    const auto r = rectest::recordSession(session, options, meta);
    QVERIFY2(r.started && r.pushed, r.error.c_str());
    const recording::Recording rec = recording::readRecording(dir.path().toStdString());
    QVERIFY(rec.criticalDistance.segments.empty());
    QVERIFY(rec.criticalDistance.time.empty());
    QVERIFY(rec.temperature.segments.empty());
    QCOMPARE(rec.temperature.burrC.size(), rec.drillPoses.size());  // the burr's is still there
    QVERIFY(rec.warnings.empty());
    QVERIFY(!rec.drillPoses.empty());
  }
};

QTEST_GUILESS_MAIN(TestCriticalDistanceRecording)
#include "test_critical_distance_recording.moc"
