// Gaze on segments through the recorded segmentation camera, end to end with the real
// SessionRecorder: camera frames land in the batch file whose time span holds them (frames of the
// wrong size are dropped and counted), and `metricsInput` -> the metrics' gaze object names each
// fixation's segment and sums dwell per segment, across batch-file rotations, with a scene that
// swaps its segments halfway through, the bottom of the view showing no surface (norm_pos is
// bottom-up, images top-down), and gaze after the camera stopped. Also: shared segment colours,
// the segmentation camera off, and the file of a SIGKILLed recorder.
//   test_gaze_segments --write-sample DIR   (the 4.5-s recording below: the h5py check's sample)
//   test_gaze_segments --child-realtime DIR (records in real time until killed; "started" first)
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <thread>

#include "SyntheticSession.h"
#include "core/CameraFrame.h"
#include "io/replay/GazeSegmentation.h"
#include "io/recording/Hdf5Util.h"
#include "io/recording/RecordingFileReader.h"
#include "io/replay/RecordingMetrics.h"
#include "io/recording/RecordingSchema.h"
#include "io/recording/SessionReader.h"
#include "io/recording/SessionRecorder.h"

using namespace fivrs;

namespace {

constexpr int kW = 64, kH = 48;  // small frames: the layout is what is tested, not the size
constexpr double kSeconds = 4.5, kCameraUntil = 4.0, kSwapAt = 2.0, kFramePeriod = 0.1;
constexpr double kGazeRate = 120.0, kDt = 1.0 / kGazeRate;

// The scene every frame shows: the top three quarters split into a left and a right half
// (segment A = Bone on the left, B = Facial nerve on the right; swapped from kSwapAt on), the
// bottom quarter black (no surface).
CameraFrame frameAt(double time, bool segmentation = true) {
  const recording::RecordingMetadata meta = rectest::SyntheticSession::metadata();
  const uint32_t a = recording::segmentColourKey(meta.segments[0].colour);
  const uint32_t b = recording::segmentColourKey(meta.segments[1].colour);
  const bool swapped = time >= kSwapAt - 1e-9;
  CameraFrame f;
  f.time = time;
  f.width = kW;
  f.height = kH;
  f.left.assign(std::size_t(kW * kH * 3), 90);
  f.right.assign(std::size_t(kW * kH * 3), 110);
  f.depthMm.assign(std::size_t(kW * kH), 250.0f);
  if (!segmentation) return f;
  f.segmentation.assign(std::size_t(kW * kH * 3), 0);
  for (int row = 0; row < kH * 3 / 4; ++row)
    for (int col = 0; col < kW; ++col) {
      const uint32_t c = (col < kW / 2) != swapped ? a : b;
      uint8_t* p = &f.segmentation[std::size_t(row * kW + col) * 3];
      p[0] = uint8_t(c >> 16), p[1] = uint8_t(c >> 8), p[2] = uint8_t(c);
    }
  return f;
}

std::vector<CameraFrame> cameraScript(bool segmentation = true) {
  std::vector<CameraFrame> frames;
  for (int k = 0; k * kFramePeriod < kCameraUntil - 1e-9; ++k) {
    frames.push_back(frameAt(k * kFramePeriod, segmentation));
    if (k == 5) {  // a frame of another size, as a misconfigured camera would send: dropped
      CameraFrame wrong = frameAt(k * kFramePeriod + 0.05, segmentation);
      wrong.width = kW / 2;
      frames.push_back(wrong);
    }
  }
  return frames;
}

// Gaze fixations (120 Hz, all confident) and what each looks at. Boundaries are multiples of
// 1/120 s, so each stretch holds an exact number of samples. The nearest frame of a sample
// decides: from 1.95 s on that is the swapped frame at 2.0 s; after 4.1 s no frame is within
// 0.2 s (the camera stopped at 3.9 s).
struct Target {
  double from, to, x, y;
  const char* segment;  // of the fixation (majority of its samples); nullptr: none
};
const Target kTargets[] = {
    {0.0, 0.5, 0.25, 0.5, "Bone"},          {0.5, 1.0, 0.75, 0.3, "Facial nerve"},
    {1.0, 1.5, 0.25, 0.9, "Bone"},          // top of the view: y up
    {1.5, 2.3, 0.75, 0.5, "Facial nerve"},  // 0.45 s nerve, then 0.35 s bone (swapped)
    {2.3, 3.0, 0.25, 0.5, "Facial nerve"},  {3.0, 3.6, 0.75, 0.5, "Bone"},
    {3.6, 4.0, 0.25, 0.1, nullptr},         // the bottom quarter: black, no surface
    {4.0, 4.5, 0.75, 0.5, nullptr},         // 0.1 s bone (frame 3.9), 0.4 s without a frame
};
constexpr double kDwellBone = 0.5 + 0.5 + 0.35 + 0.6 + 0.1, kDwellNerve = 0.5 + 0.45 + 0.7;

std::vector<sim::GazeSample> gazeScript() {
  std::vector<sim::GazeSample> gaze;
  for (int n = 0;; ++n) {
    const double t = 0.0003 + n * kDt;  // never on a frame's or a state's time
    if (t >= kSeconds) break;
    for (const Target& target : kTargets)
      if (t >= target.from && t < target.to) {
        sim::GazeSample g;
        g.time = t;
        g.normX = target.x + 0.002 * (n % 3 - 1);
        g.normY = target.y;
        g.confidence = 0.95;
        gaze.push_back(g);
      }
  }
  return gaze;
}

recording::RecorderOptions options(const std::string& folder) {
  recording::RecorderOptions o;
  o.folder = folder;
  o.sessionId = "segments";
  o.batchSeconds = 1.0;
  o.gaze = true;
  o.cameraWidth = kW;
  o.cameraHeight = kH;
  return o;
}

sim::ChannelOptions recorderChannel() {
  sim::ChannelOptions o;
  o.occupancy = false;
  return o;
}

// The simulation's states at 1 kHz (ten times real time, or real time) and from the same thread
// the tracker (50 ms behind) and the cameras (at their time): what a session hands the recorder.
// `seconds` < 0: until the process is killed.
void produce(sim::SimulationChannel& channel, recording::SessionRecorder& recorder, const std::vector<CameraFrame>& frames,
             const std::vector<sim::GazeSample>& gaze, double seconds, bool realtime) {
  std::size_t g = 0, f = 0;
  const auto zero = std::chrono::steady_clock::now();
  for (std::size_t n = 0; seconds < 0 || n < std::size_t(std::llround(seconds * 1000)); ++n) {
    sim::DrillState st;
    st.tick = n;
    st.time = double(n) / 1000.0;
    st.burrSpec = sim::Burr{4.0, sim::BurrType::Cutting};
    if (realtime) std::this_thread::sleep_until(zero + std::chrono::microseconds(n * 1000));
    while (!channel.states()->push(st)) std::this_thread::sleep_for(std::chrono::microseconds(200));
    if (!realtime && n % 10 == 9) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    for (; g < gaze.size() && gaze[g].time <= st.time - 0.05; ++g) recorder.gazeInput().push(gaze[g]);
    // The queue is short (a real session drops when the disk falls behind); here nothing may be.
    for (; f < frames.size() && frames[f].time <= st.time; ++f)
      while (!recorder.cameraInput().push(frames[f])) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  for (; g < gaze.size(); ++g) recorder.gazeInput().push(gaze[g]);
}

struct Recorded {
  std::vector<std::string> files;
  recording::RecorderStats stats;
  std::string error;
};

Recorded record(const std::string& folder, const std::vector<CameraFrame>& frames) {
  sim::SimulationChannel channel(recorderChannel());
  recording::SessionRecorder recorder(options(folder), rectest::SyntheticSession::metadata(), channel);
  recorder.start();
  produce(channel, recorder, frames, gazeScript(), kSeconds, false);
  recorder.stop();
  return {recorder.files(), recorder.stats(), recorder.lastError()};
}

// Rows of `name` in a file's /vision_data/continuous_data, and its times.
hsize_t visionRows(const std::string& path, const char* name, std::vector<double>* time = nullptr) {
  recording::QuietHdf5Errors quiet;
  bool interrupted = false;
  const H5::H5File f = recording::openRecordingFile(path, &interrupted);
  const H5::DataSet d = f.openDataSet(std::string(recording::kVisionGroup) + "/" + name);
  hsize_t dims[4] = {0, 0, 0, 0};
  d.getSpace().getSimpleExtentDims(dims);
  if (time) {
    time->resize(std::size_t(dims[0]));
    if (dims[0]) d.read(time->data(), H5::PredType::NATIVE_DOUBLE);
  }
  return dims[0];
}

// True once the recording in `folder` has a second file with committed camera frames (read as
// another process would, while it is written).
bool secondFileHasFrames(const QString& folder) {
  try {
    const recording::Recording rec = recording::readRecording(folder.toStdString());
    return rec.files.size() >= 2 && visionRows(rec.files[1], "time") > 0;
  } catch (const std::exception&) {
    return false;  // its second file is being created: not readable yet
  } catch (const H5::Exception&) {
    return false;
  }
}

QJsonObject gazeJson(const recording::Recording& rec) {
  const sim::SessionMetrics m = sim::computeSessionMetrics(recording::metricsInput(rec));
  return QJsonDocument::fromJson(QByteArray::fromStdString(m.toJson())).object()["gaze"].toObject();
}

QString notesText(const QJsonObject& gaze) {
  QStringList notes;
  for (const QJsonValue& n : gaze["notes"].toArray()) notes << n.toString();
  return notes.join("; ");
}

int writeSample(const std::string& folder) {
  const Recorded r = record(folder, cameraScript());
  for (const std::string& f : r.files) std::printf("%s\n", f.c_str());
  return r.error.empty() ? 0 : 5;
}

// Records the scene in real time (frames and gaze repeating every kSeconds) until killed.
int childRealtime(const std::string& folder) {
  sim::SimulationChannel channel(recorderChannel());
  recording::SessionRecorder recorder(options(folder), rectest::SyntheticSession::metadata(), channel);
  if (!recorder.start()) return 3;
  std::printf("started\n");
  std::fflush(stdout);
  std::vector<CameraFrame> frames = cameraScript();
  frames.erase(std::remove_if(frames.begin(), frames.end(), [](const CameraFrame& f) { return f.width != kW; }), frames.end());
  produce(channel, recorder, frames, gazeScript(), -1, true);
  return 0;
}

}  // namespace

class TestGazeSegments : public QObject {
  Q_OBJECT
 private slots:
  void framesLandInTheFileOfTheirTime() {
    QTemporaryDir dir;
    const std::vector<CameraFrame> frames = cameraScript();
    const Recorded r = record(dir.path().toStdString(), frames);
    QVERIFY2(r.error.empty(), r.error.c_str());
    QCOMPARE(r.files.size(), std::size_t(5));  // 4.5 s in 1-s batches
    QCOMPARE(r.stats.cameraFrames, uint64_t(frames.size() - 1));
    QCOMPARE(r.stats.dropped, uint64_t(1));  // the frame of the wrong size
    std::size_t total = 0;
    for (std::size_t k = 0; k < r.files.size(); ++k) {
      std::vector<double> time;
      const hsize_t rows = visionRows(r.files[k], "time", &time);
      for (double t : time)
        QVERIFY2(t >= double(k) && t < double(k + 1), qPrintable(QString("frame at %1 s in file %2").arg(t).arg(k)));
      QCOMPARE(rows, hsize_t(k < 4 ? 10 : 0));  // the camera stopped at 4 s
      for (const char* name : {"l_img", "r_img", "segm", "depth"}) QCOMPARE(visionRows(r.files[k], name), rows);
      total += rows;
    }
    QCOMPARE(total, frames.size() - 1);
  }

  void fixationsAndDwellOnSegments() {
    QTemporaryDir dir;
    const Recorded r = record(dir.path().toStdString(), cameraScript());
    QVERIFY2(r.error.empty(), r.error.c_str());
    const recording::Recording rec = recording::readRecording(dir.path().toStdString());
    const std::vector<sim::GazeSample> script = gazeScript();
    QCOMPARE(rec.gaze.size(), script.size());

    const recording::GazeSegments s = recording::segmentGaze(rec.files, rec.meta.segments, rec.gaze);
    QCOMPARE(s.frames, std::size_t(40));
    QCOMPARE(s.framesRead, std::size_t(40));
    QCOMPARE(s.withoutFrame, std::size_t(std::llround((kSeconds - 4.1) * kGazeRate)));

    const QJsonObject g = gazeJson(rec);
    const QJsonArray fixations = g["fixations"].toArray();
    QCOMPARE(fixations.size(), int(std::size(kTargets)));
    for (int k = 0; k < fixations.size(); ++k) {
      const QJsonObject f = fixations[k].toObject();
      const Target& t = kTargets[k];
      QVERIFY2(std::abs(f["start"].toDouble() - t.from) < kDt, qPrintable(QString("fixation %1 starts at %2").arg(k).arg(f["start"].toDouble())));
      const QJsonValue segment = f["segment"];
      if (t.segment) QVERIFY2(segment.toString() == t.segment, qPrintable(QString("fixation %1: %2").arg(k).arg(segment.toString())));
      else QVERIFY2(segment.isNull(), qPrintable(QString("fixation %1: %2").arg(k).arg(segment.toString())));
    }
    // Each stretch holds an exact number of samples, each counting 1/120 s.
    const QJsonObject dwell = g["dwell_s"].toObject();
    QCOMPARE(dwell.size(), 2);
    QVERIFY2(std::abs(dwell["Bone"].toDouble() - kDwellBone) < kDt, qPrintable(QString::number(dwell["Bone"].toDouble())));
    QVERIFY2(std::abs(dwell["Facial nerve"].toDouble() - kDwellNerve) < kDt,
             qPrintable(QString::number(dwell["Facial nerve"].toDouble())));
    QVERIFY2(notesText(g).contains("more than 0.2 s from any segmentation frame"), qPrintable(notesText(g)));
  }

  void sharedColoursCountForNoSegment() {
    QTemporaryDir dir;
    record(dir.path().toStdString(), cameraScript());
    recording::Recording rec = recording::readRecording(dir.path().toStdString());
    // A third segment drawn in Bone's colour: gaze on that colour cannot say which of the two.
    rec.meta.segments.push_back({3, 0, "Dura", rec.meta.segments[0].colour, false});
    const QJsonObject g = gazeJson(rec);
    const QJsonObject dwell = g["dwell_s"].toObject();
    QCOMPARE(dwell.keys(), QStringList{"Facial nerve"});
    QVERIFY(std::abs(dwell["Facial nerve"].toDouble() - kDwellNerve) < kDt);
    QVERIFY(g["fixations"].toArray()[0].toObject()["segment"].isNull());
    QCOMPARE(g["fixations"].toArray()[1].toObject()["segment"].toString(), QString("Facial nerve"));
    QVERIFY2(notesText(g).contains("segments 'Bone', 'Dura' share the colour (230, 217, 179)"), qPrintable(notesText(g)));
    // Black is the background: a black segment is never seen.
    const recording::SegmentColours black = recording::segmentColours({{1, 0, "Soot", {0, 0, 0}, false}});
    QVERIFY(black.lookup.empty());
    QCOMPARE(black.notes.size(), std::size_t(1));
    // Nor is one of the drill's grey: those pixels are the drill.
    const double grey = kDrillSegmentationRgb[0] / 255.0;
    const recording::SegmentColours drill = recording::segmentColours({{1, 0, "Steel", {grey, grey, grey}, false}});
    QVERIFY(drill.lookup.empty());
    QCOMPARE(drill.notes.size(), std::size_t(1));
    QVERIFY2(QString::fromStdString(drill.notes[0]).contains("drill's colour"), drill.notes[0].c_str());
  }

  void segmentationCameraOff() {
    QTemporaryDir dir;
    const Recorded r = record(dir.path().toStdString(), cameraScript(false));
    QVERIFY2(r.error.empty(), r.error.c_str());
    QCOMPARE(visionRows(r.files[0], "segm"), hsize_t(0));
    QCOMPARE(visionRows(r.files[0], "time"), hsize_t(10));
    const recording::Recording rec = recording::readRecording(dir.path().toStdString());
    const QJsonObject g = gazeJson(rec);
    QCOMPARE(g["fixations"].toArray().size(), int(std::size(kTargets)));
    for (const QJsonValue& f : g["fixations"].toArray()) QVERIFY(f.toObject()["segment"].isNull());
    QVERIFY(g["dwell_s"].toObject().isEmpty());
    QVERIFY2(notesText(g).contains("no segmentation camera frames"), qPrintable(notesText(g)));
  }

  void killedRecorderFileStillMapsGaze() {
    QTemporaryDir dir;
    const QString folder = dir.path() + "/killed";
    QProcess child;
    child.start(QCoreApplication::applicationFilePath(), {"--child-realtime", folder});
    QVERIFY(child.waitForStarted(10000));
    QVERIFY(child.waitForReadyRead(20000));
    QCOMPARE(child.readLine().trimmed(), QByteArray("started"));
    // Late in the second file: the first is closed, the second is being written and holds
    // committed camera frames.
    QTRY_VERIFY_WITH_TIMEOUT(secondFileHasFrames(folder), 20000);
    ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
    QVERIFY(child.waitForFinished(10000));
    const recording::Recording rec = recording::readRecording(folder.toStdString());
    QVERIFY(rec.files.size() >= 2);
    QVERIFY(std::any_of(rec.warnings.begin(), rec.warnings.end(), [](const std::string& w) { return w.find("was not closed") != std::string::npos; }));
    QVERIFY2(visionRows(rec.files[1], "time") > 0, "the killed file's frames up to its last flush");
    const recording::GazeSegments s = recording::segmentGaze(rec.files, rec.meta.segments, rec.gaze);
    QVERIFY(s.frames >= 10);
    const QJsonObject g = gazeJson(rec);
    QVERIFY2(g["dwell_s"].toObject()["Bone"].toDouble() > 0.45, qPrintable(QJsonDocument(g).toJson()));
    QCOMPARE(g["fixations"].toArray()[0].toObject()["segment"].toString(), QString("Bone"));
    // h5py opens the killed file (swmr=True) and finds /vision_data's shapes.
    if (QProcess::execute("/usr/bin/python3", {"-c", "import h5py"}) != 0) return;
    QProcess py;
    py.start("/usr/bin/python3", {QString(FIVRS_RECORDING_TEST_DIR) + "/check_recording.py", "--killed", folder});
    QVERIFY(py.waitForFinished(60000));
    QVERIFY2(py.exitCode() == 0, py.readAllStandardOutput().constData());
  }
};

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--write-sample") == 0) return writeSample(argv[2]);
  if (argc == 3 && std::strcmp(argv[1], "--child-realtime") == 0) return childRealtime(argv[2]);
  QCoreApplication app(argc, argv);
  TestGazeSegments test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_gaze_segments.moc"
