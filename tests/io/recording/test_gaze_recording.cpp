// Eye-tracker samples through the session recorder (/gaze_data): they land in the batch file
// whose time span holds them although they arrive later than the simulation's data, bit for
// bit, across file rotations; a tracker later than the recorder waits loses nothing; a session
// without a tracker has no /gaze_data; and the metrics of the recording have the gaze object.
//   test_gaze_recording --write-sample DIR   (3.5 s, 1-s batches: the h5py check's sample)
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>

#include "SyntheticSession.h"
#include "io/recording/Hdf5Util.h"
#include "io/recording/RecordingFileReader.h"
#include "io/replay/RecordingMetrics.h"
#include "io/recording/RecordingSchema.h"
#include "io/recording/SessionReader.h"
#include "io/recording/SessionRecorder.h"

using namespace fivrs;

namespace {

struct GazeScript {
  std::vector<sim::GazeSample> gaze;
  std::vector<sim::PupilSample> pupil;
};

// 120 Hz gaze fixating (0.3, 0.3), (0.7, 0.6), (0.5, 0.8) for 0.5 s each in turn, a blink
// (confidence 0.05) over [1.2, 1.35), gaze_point_3d on every other sample; per frame a pupil
// sample of eye 0 (mm) and eye 1 (px). Times are not multiples of 1/1000, so they never equal a
// state's time.
GazeScript makeScript(double seconds) {
  GazeScript s;
  const double targets[3][2] = {{0.3, 0.3}, {0.7, 0.6}, {0.5, 0.8}};
  for (int n = 0;; ++n) {
    const double t = 0.0003 + n / 120.0;
    if (t >= seconds) break;
    const int which = int(t / 0.5) % 3;
    sim::GazeSample g;
    g.time = t;
    g.normX = targets[which][0] + 0.001 * (n % 3 - 1);
    g.normY = targets[which][1];
    g.confidence = (t >= 1.2 && t < 1.35) ? 0.05 : 0.95;
    if (n % 2 == 0) {
      g.has3d = true;
      g.point3d[0] = 10 * g.normX, g.point3d[1] = 10 * g.normY, g.point3d[2] = 500;
    }
    s.gaze.push_back(g);
    s.pupil.push_back({t, 0, 3.5 + 0.001 * (n % 10), true, 0.9});
    s.pupil.push_back({t, 1, 45.0, false, 0.8});
  }
  return s;
}

recording::RecorderOptions options(const std::string& folder, bool gaze) {
  recording::RecorderOptions o;
  o.folder = folder;
  o.sessionId = "gaze";
  o.batchSeconds = 1.0;
  o.gaze = gaze;
  return o;
}

// The simulation (states at 1 kHz, ten times faster than real time, so that the recorder drains
// many times per batch as it does in a session) and, from the same thread, the eye tracker: each
// sample is handed to the recorder once the simulation is `lagS` past it.
void produce(sim::SimulationChannel& channel, recording::SessionRecorder& recorder, const GazeScript& script,
             double seconds, double lagS) {
  std::size_t g = 0, p = 0;
  const auto ticks = std::size_t(std::llround(seconds * 1000));
  for (std::size_t n = 0; n < ticks; ++n) {
    sim::DrillState st;
    st.tick = n;
    st.time = double(n) / 1000.0;
    st.burrSpec = sim::Burr{4.0, sim::BurrType::Cutting};
    while (!channel.states()->push(st)) std::this_thread::sleep_for(std::chrono::microseconds(200));
    if (n % 10 == 9) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    for (; g < script.gaze.size() && script.gaze[g].time <= st.time - lagS; ++g) recorder.gazeInput().push(script.gaze[g]);
    for (; p < script.pupil.size() && script.pupil[p].time <= st.time - lagS; ++p)
      recorder.gazeInput().push(script.pupil[p]);
  }
  for (; g < script.gaze.size(); ++g) recorder.gazeInput().push(script.gaze[g]);
  for (; p < script.pupil.size(); ++p) recorder.gazeInput().push(script.pupil[p]);
}

sim::ChannelOptions recorderChannel() {
  sim::ChannelOptions o;
  o.occupancy = false;
  return o;
}

struct Recorded {
  std::vector<std::string> files;
  recording::RecorderStats stats;
  std::string error;
};

Recorded record(const std::string& folder, const GazeScript& script, double seconds, double lagS, bool gaze) {
  sim::SimulationChannel channel(recorderChannel());
  recording::SessionRecorder recorder(options(folder, gaze), rectest::SyntheticSession::metadata(), channel);
  recorder.start();
  produce(channel, recorder, script, seconds, lagS);
  recorder.stop();
  return {recorder.files(), recorder.stats(), recorder.lastError()};
}

// The rows of one file alone.
recording::Recording readOne(const std::string& path) {
  recording::QuietHdf5Errors quiet;
  bool interrupted = false;
  const H5::H5File f = recording::openRecordingFile(path, &interrupted);
  recording::Recording r;
  recording::readFileRows(f, path, rectest::SyntheticSession::metadata(), r);
  return r;
}

bool sameGaze(const sim::GazeSample& a, const sim::GazeSample& b) {
  if (a.time != b.time || a.normX != b.normX || a.normY != b.normY || a.confidence != b.confidence || a.has3d != b.has3d)
    return false;
  for (int c = 0; c < 3 && a.has3d; ++c)
    if (a.point3d[c] != b.point3d[c]) return false;
  return a.has3d || (std::isnan(b.point3d[0]) && std::isnan(b.point3d[1]) && std::isnan(b.point3d[2]));
}

bool samePupil(const sim::PupilSample& a, const sim::PupilSample& b) {
  return a.time == b.time && a.eye == b.eye && a.diameter == b.diameter && a.millimetres == b.millimetres &&
         a.confidence == b.confidence;
}

// Pupil samples of the script in the reader's order (by time; eye 0 before eye 1 at one time).
std::vector<sim::PupilSample> byTime(std::vector<sim::PupilSample> p) {
  std::stable_sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  return p;
}

int writeSample(const std::string& folder) {
  const Recorded r = record(folder, makeScript(3.5), 3.5, 0.05, true);
  for (const std::string& f : r.files) std::printf("%s\n", f.c_str());
  return r.error.empty() && r.stats.dropped == 0 ? 0 : 5;
}

}  // namespace

class TestGazeRecording : public QObject {
  Q_OBJECT
 private slots:
  void gazeLandsInTheFileOfItsTime() {
    QTemporaryDir dir;
    const GazeScript script = makeScript(3.5);
    // 50 ms behind the simulation, as Pupil Capture's processing and the network make it.
    const Recorded r = record(dir.path().toStdString(), script, 3.5, 0.05, true);
    QVERIFY2(r.error.empty(), r.error.c_str());
    QCOMPARE(r.files.size(), std::size_t(4));
    QCOMPARE(r.stats.gaze, uint64_t(script.gaze.size()));
    QCOMPARE(r.stats.pupil, uint64_t(script.pupil.size()));
    QCOMPARE(r.stats.dropped, uint64_t(0));

    std::size_t gaze = 0, pupil = 0;
    for (std::size_t k = 0; k < r.files.size(); ++k) {
      const recording::Recording one = readOne(r.files[k]);
      QVERIFY2(!one.gaze.empty(), r.files[k].c_str());
      for (const sim::GazeSample& g : one.gaze)
        QVERIFY2(g.time >= double(k) && g.time < double(k + 1),
                 qPrintable(QString("gaze at %1 s in file %2").arg(g.time).arg(k)));
      for (const sim::PupilSample& p : one.pupil) QVERIFY(p.time >= double(k) && p.time < double(k + 1));
      gaze += one.gaze.size();
      pupil += one.pupil.size();
    }
    QCOMPARE(gaze, script.gaze.size());
    QCOMPARE(pupil, script.pupil.size());

    // The whole session, bit for bit (NaN where no 3D point was sent).
    const recording::Recording rec = recording::readRecording(dir.path().toStdString());
    QCOMPARE(rec.gaze.size(), script.gaze.size());
    for (std::size_t n = 0; n < rec.gaze.size(); ++n)
      QVERIFY2(sameGaze(script.gaze[n], rec.gaze[n]), qPrintable(QString("gaze sample %1 differs").arg(n)));
    const std::vector<sim::PupilSample> expected = byTime(script.pupil);
    QCOMPARE(rec.pupil.size(), expected.size());
    for (std::size_t n = 0; n < rec.pupil.size(); ++n)
      QVERIFY2(samePupil(expected[n], rec.pupil[n]), qPrintable(QString("pupil sample %1 differs").arg(n)));
    QVERIFY(std::abs(rec.endTime() - 3.499) < 1e-9);
  }

  void trackerLaterThanTheWaitLosesNothing() {
    QTemporaryDir dir;
    const GazeScript script = makeScript(3.5);
    // 0.6 s late, beyond RecorderOptions::gazeLagSeconds (0.25): some land in the next file.
    const Recorded r = record(dir.path().toStdString(), script, 3.5, 0.6, true);
    QVERIFY2(r.error.empty(), r.error.c_str());
    QCOMPARE(r.stats.gaze, uint64_t(script.gaze.size()));
    const recording::Recording rec = recording::readRecording(dir.path().toStdString());
    QCOMPARE(rec.gaze.size(), script.gaze.size());
    for (std::size_t n = 0; n < rec.gaze.size(); ++n) QVERIFY(sameGaze(script.gaze[n], rec.gaze[n]));
    QCOMPARE(rec.pupil.size(), script.pupil.size());
  }

  void noGazeGroupsWithoutATracker() {
    QTemporaryDir dir;
    const GazeScript script = makeScript(1.5);
    const Recorded r = record(dir.path().toStdString(), script, 1.5, 0.05, false);
    QVERIFY2(r.error.empty(), r.error.c_str());
    QCOMPARE(r.stats.gaze, uint64_t(0));
    QCOMPARE(r.stats.dropped, uint64_t(script.gaze.size() + script.pupil.size()));
    for (const std::string& path : r.files) {
      recording::QuietHdf5Errors quiet;
      bool interrupted = false;
      const H5::H5File f = recording::openRecordingFile(path, &interrupted);
      QVERIFY(!recording::pathExists(f, recording::kGazeDataGroup));
    }
    const recording::Recording rec = recording::readRecording(dir.path().toStdString());
    QVERIFY(rec.gaze.empty() && rec.pupil.empty());
    QVERIFY(!recording::metricsInput(rec).gaze.size());
  }

  void metricsOfTheRecordingHaveGaze() {
    QTemporaryDir dir;
    record(dir.path().toStdString(), makeScript(3.5), 3.5, 0.05, true);
    const recording::Recording rec = recording::readRecording(dir.path().toStdString());
    const sim::SessionMetrics m = sim::computeSessionMetrics(recording::metricsInput(rec));
    const QJsonObject json = QJsonDocument::fromJson(QByteArray::fromStdString(m.toJson())).object();
    QVERIFY(json.contains("gaze"));
    const QJsonObject g = json["gaze"].toObject();
    QCOMPARE(g["samples"].toInt(), int(rec.gaze.size()));
    // Seven 0.5-s fixations; the blink cuts the third into two (before and after it).
    const QJsonArray fixations = g["fixations"].toArray();
    QCOMPARE(fixations.size(), 8);
    for (const QJsonValue& v : fixations) {
      const QJsonObject f = v.toObject();
      QVERIFY(f["duration"].toDouble() >= 0.1);
      QVERIFY(f["segment"].isNull());
    }
    QVERIFY(std::abs(fixations[1].toObject()["start"].toDouble() - 0.5) < 0.01);
    QVERIFY(std::abs(fixations[1].toObject()["position"].toArray()[0].toDouble() - 0.7) < 0.002);
    QCOMPARE(g["blinks"].toArray().size(), 1);
    QVERIFY(std::abs(g["blinks"].toArray()[0].toObject()["start"].toDouble() - 1.2) < 0.01);
    QVERIFY(g["dwell_s"].toObject().isEmpty());
    // No cameras recorded (no /vision_data): the metrics say why there are no segments.
    QVERIFY(g["notes"].toArray().first().toString().contains("no segmentation camera frames"));
    QVERIFY(std::abs(g["pupil_diameter_mean"].toObject()["0"].toDouble() - 3.5045) < 1e-3);
    QCOMPARE(g["pupil_diameter_mean"].toObject()["1"].toDouble(), 45.0);
  }
};

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--write-sample") == 0) return writeSample(argv[2]);
  QCoreApplication app(argc, argv);
  TestGazeRecording test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_gaze_recording.moc"
