// Recording figures (io/recording):
//   record_cpu_share_10hz, record_cpu_share_30hz: CPU of the recording (one core = 1) while a
//       session is recorded in real time: 1 kHz poses + forces, removals and events from a real
//       drilling run, plus two 640x480 RGB images, a depth and a segmentation image per frame at
//       10 Hz (FIVRS's rate) or 30 Hz. The images go through the recorder's camera writer
//       (io/recording/VisionWriter) in a thread of their own (RecordCamera.cpp), compressed
//       the recorder's default way (LZ4); rendered-looking synthetic full-field frames.
//   record_cpu_share_10hz_rendered, _30hz_rendered: the same with frames the recording cameras
//       rendered of the demo anatomy (needs a display).
//   record_cpu_share_10hz_deflate, record_size_ratio_vs_gzip6_cameras_deflate: the same 10 Hz
//       figures with the other camera compression, so the default stays a measured choice.
//   record_size_ratio_vs_gzip6: the recorder's bytes per simulated minute over the same data
//       written plainly (raw little-endian arrays, one gzip-6 stream); physics only.
//   record_size_ratio_vs_gzip6_cameras: the same with the 10 Hz camera frames on both sides.
//   record_replay_load_s_20min: readRecording() of a 20-minute session.
//
// Where the data comes from: 20 s of the real simulation (the DrillEngine every front starts,
// 4 mm cutting burr stroking over a 20 mm bone block at 0.1 mm voxels, with device-like jitter on
// the goal) is run once and captured from one of its channels; the live runs replay it tick by
// tick into the recorder's channel in real time, the 20-minute session repeats it 60 times (time,
// tick and event_index shifted), faster than real time. The recorder is driven alone, on a
// channel of its own, on purpose: what is measured is the recorder's cost at a known input rate,
// not the simulation's (fivrs-bench's drill figures measure that).
//
// How the recorder's CPU is measured: its thread names itself "fivrs-recorder"; its CPU time is
// read from /proc/self/task/<tid>/schedstat (nanoseconds on the CPU) just before stop(); what
// stop() costs after that (the last drain, closing the file: the thread is gone then) is the
// process CPU clock across stop() minus the calling thread's own; start() (creating the first
// file, on the caller) is the caller's thread CPU clock across it. The image writer and the
// producer measure their own threads with CLOCK_THREAD_CPUTIME_ID.
#include "RecordBench.h"

#include <map>

namespace fivrs::bench {
namespace {

using namespace record;
constexpr recording::CameraCompression kDefaultCameras = recording::kDefaultCameraCompression;

// ---------------------------------------------------------------------------------------------
// The peer layout: every dataset of the recording as raw little-endian rows, one after the other,
// in one gzip stream at level 6 (what `np.save` of each array piped through `gzip -6` gives).

class GzipCounter {
 public:
  GzipCounter() { deflateInit2(&z_, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY); }
  ~GzipCounter() { deflateEnd(&z_); }
  void add(const void* data, std::size_t n) { run(data, n, Z_NO_FLUSH); }
  template <typename T> void put(const T& v) { add(&v, sizeof v); }
  void putString(const std::string& s, std::size_t width) {
    std::string f = s.substr(0, width);
    f.resize(width, '\0');
    add(f.data(), width);
  }
  uint64_t finish() {
    run(nullptr, 0, Z_FINISH);
    return bytes_;
  }

 private:
  void run(const void* data, std::size_t n, int flush) {
    z_.next_in = static_cast<Bytef*>(const_cast<void*>(data));
    z_.avail_in = static_cast<uInt>(n);
    do {
      z_.next_out = out_;
      z_.avail_out = sizeof out_;
      deflate(&z_, flush);
      bytes_ += sizeof out_ - z_.avail_out;
    } while (z_.avail_out == 0 || (flush == Z_FINISH && z_.avail_in > 0));
  }
  z_stream z_{};
  Bytef out_[1 << 16];
  uint64_t bytes_ = 0;
};

uint64_t gzip6Bytes(const recording::Recording& rec) {
  GzipCounter z;
  for (const auto* poses : {&rec.drillPoses, &rec.burrPoses}) {
    for (const auto& p : *poses) z.put(p.time);
    for (const auto& p : *poses) {
      z.put(p.pose.position);
      z.put(p.pose.rotation);
    }
  }
  for (const auto& w : rec.wrenches) z.put(w.time);
  for (const auto& w : rec.wrenches) {
    z.put(w.force);
    z.put(w.torque);
  }
  for (const auto& r : rec.removals) {
    const int32_t ijk[3] = {r.i, r.j, r.k};
    z.put(ijk);
  }
  for (const auto& r : rec.removals) z.put(r.label);
  for (const auto& r : rec.removals) z.put(r.layer);
  for (const auto& r : rec.removals) z.put(r.time);
  for (const auto& r : rec.removals) z.put(r.eventIndex);
  for (const auto& r : rec.restorations) {
    const int32_t ijk[3] = {r.i, r.j, r.k};
    z.put(ijk);
  }
  for (const auto& r : rec.restorations) z.put(r.label);
  for (const auto& r : rec.restorations) z.put(r.layer);
  for (const auto& r : rec.restorations) z.put(r.time);
  for (const auto& r : rec.restorations) z.put(r.removalsBefore);
  for (const auto& e : rec.events) z.put(e.time);
  for (const auto& e : rec.events) z.putString(e.kind, 32);
  for (const auto& e : rec.events) z.putString(e.value, 64);
  for (const auto& e : rec.events) z.put(e.number);
  for (const auto& b : rec.burrChanges) z.put(b.burr.diameterMm);
  for (const auto& b : rec.burrChanges) z.putString(sim::burrTypeName(b.burr.type), 16);
  for (const auto& b : rec.burrChanges) z.put(b.time);
  return z.finish();
}

// ---------------------------------------------------------------------------------------------
// A live session: the capture replayed in real time into the recorder, images at `imageHz`
// written alongside by VisionWriter.

struct LiveRun {
  double wall = 0, simSeconds = 0;
  double recorderCpu = 0, recorderThreadCpu = 0, startCpu = 0, stopCpu = 0;
  double imageCpu = 0;
  ProducerResult producer;
  VisionResult vision;
  recording::RecorderStats stats;
  std::string recorderError;
  uint64_t recordingBytes = 0, gzipBytes = 0, recordedStates = 0, recordedRemovals = 0;
  int files = 0;
  std::size_t maxStateBacklog = 0, maxRemovalBacklog = 0;
  std::string error;
  // CPU seconds per second of session: above 1, one core cannot keep up.
  double share() const { return (recorderCpu + imageCpu) / simSeconds; }
};

// Which camera frames a live run writes.
enum class Frames { Synthetic, Rendered };

LiveRun runLive(double imageHz, recording::CameraCompression compression, Frames which) {
  LiveRun res;
  const Capture& c = capture();
  std::string why;
  const std::vector<CameraFrame>& frames = which == Frames::Rendered ? renderedCameraFrames(&why) : syntheticFrames();
  if (frames.empty()) {
    res.error = "no camera frames: " + why;
    return res;
  }
  QTemporaryDir dir;
  sim::ChannelOptions co;
  co.occupancy = false;
  sim::SimulationChannel channel(co);
  recording::RecorderOptions ro;
  ro.folder = dir.filePath("session").toStdString();
  ro.sessionId = "bench";
  recording::SessionRecorder recorder(ro, c.meta, channel);
  const double main0 = threadCpu();
  if (!recorder.start()) {
    res.error = "recorder did not start: " + recorder.lastError();
    return res;
  }
  res.startCpu = threadCpu() - main0;
  pid_t tid = 0;
  for (int i = 0; i < 200 && !tid; ++i) {
    tid = findThread("fivrs-recorder");
    if (!tid) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!tid) {
    res.error = "the recorder thread (\"fivrs-recorder\") was not found in /proc/self/task";
    return res;
  }
  const double rec0 = taskCpu(tid);
  const auto start = Clock::now() + std::chrono::milliseconds(50);
  std::atomic<bool> producing{true};
  std::thread producer([&] {
    res.producer = produce(channel, c, 1, 1.0, start);
    producing = false;
  });
  std::thread vision([&] {
    res.vision = writeVision(dir.filePath("bench_vision.h5").toStdString(), imageHz, c.seconds, start, compression, frames);
  });
  double recLast = rec0;
  while (producing) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    res.maxStateBacklog = std::max(res.maxStateBacklog, channel.states()->size());
    res.maxRemovalBacklog = std::max(res.maxRemovalBacklog, channel.removals()->size());
    const double now = taskCpu(tid);
    if (now >= 0) recLast = now;
  }
  producer.join();
  vision.join();
  res.wall = seconds(Clock::now() - start);
  const double now = taskCpu(tid);
  if (now >= 0) recLast = now;
  res.recorderThreadCpu = recLast - rec0;
  const double p0 = processCpu(), m0 = threadCpu();
  recorder.stop();
  res.stopCpu = std::max(0.0, (processCpu() - p0) - (threadCpu() - m0));
  res.recorderCpu = res.recorderThreadCpu + res.startCpu + res.stopCpu;
  res.imageCpu = res.vision.cpu;
  res.simSeconds = c.seconds;
  res.stats = recorder.stats();
  res.recorderError = recorder.lastError();
  res.recordingBytes = folderBytes(QString::fromStdString(ro.folder), &res.files);
  try {
    const recording::Recording rec = recording::readRecording(ro.folder);
    res.recordedStates = rec.drillPoses.size();
    res.recordedRemovals = rec.removals.size();
    res.gzipBytes = gzip6Bytes(rec);
  } catch (const std::exception& e) {
    res.error = std::string("reading the recording back failed: ") + e.what();
  }
  return res;
}

// The same 20 s recorded as fast as the recorder takes it (so committed only a few times): how much
// of the real-time file is partly filled chunks written more than once.
uint64_t unflushedBytes() {
  const Capture& c = capture();
  QTemporaryDir dir;
  sim::ChannelOptions co;
  co.occupancy = false;
  sim::SimulationChannel channel(co);
  recording::RecorderOptions ro;
  ro.folder = dir.filePath("session").toStdString();
  ro.sessionId = "fast";
  recording::SessionRecorder recorder(ro, c.meta, channel);
  if (!recorder.start()) return 0;
  produce(channel, c, 1, 0.0, Clock::now());
  recorder.stop();
  return folderBytes(QString::fromStdString(ro.folder));
}

const LiveRun& live(int hz, recording::CameraCompression compression = kDefaultCameras,
                    Frames which = Frames::Synthetic) {
  static std::map<std::tuple<int, recording::CameraCompression, Frames>, LiveRun> runs;
  const auto key = std::make_tuple(hz, compression, which);
  auto it = runs.find(key);
  if (it == runs.end()) it = runs.emplace(key, runLive(hz, compression, which)).first;
  return it->second;
}

QString num(double v, int digits = 3) { return QString::number(v, 'g', digits); }

QString dataLine(const Capture& c) {
  return QString("1 kHz DrillStates, %1 removals/s (%2 in %3 s) and %4 events from the real DrillSimulation "
                 "(4 mm cutting burr stroking a 20 mm bone block at 0.1 mm, device jitter), replayed into the "
                 "recorder's SimulationChannel")
      .arg(num(c.removalsPerSecond()))
      .arg(c.removals.size())
      .arg(c.seconds)
      .arg(c.events.size());
}

// How the frames are compressed, in the figures' notes.
QString codecLine(recording::CameraCompression c) {
  switch (c) {
    case recording::CameraCompression::Deflate:
      return "shuffle + deflate chunks made by libdeflate level 1 and stored with H5Dwrite_chunk (any HDF5 reader)";
    case recording::CameraCompression::Lz4:
      return "shuffle + LZ4 chunks (HDF5 filter 32004) made by liblz4 and stored with H5Dwrite_chunk (readers need "
             "the LZ4 filter plugin)";
    case recording::CameraCompression::None: return "uncompressed";
  }
  return {};
}

Figure cpuShare(int hz, recording::CameraCompression compression = kDefaultCameras, Frames which = Frames::Synthetic) {
  const LiveRun& r = live(hz, compression, which);
  const Capture& c = capture();
  if (!r.error.empty() || !r.vision.error.empty())
    return {std::nullopt, "core", "lower", QString::fromStdString("not measured: " + r.error + " " + r.vision.error)};
  QString behind;
  if (r.producer.waits > 0)
    behind += QString(" THE RECORDER FELL BEHIND: the producer waited %1 times (%2 s) for a full ring.")
                  .arg(r.producer.waits)
                  .arg(num(r.producer.waitSeconds));
  if (r.vision.late > 0)
    behind += QString(" THE IMAGE WRITER COULD NOT KEEP UP: %1 of %2 frames started more than a frame period late; "
                      "the %3 s of frames took %4 s to write.")
                  .arg(r.vision.late)
                  .arg(r.vision.written)
                  .arg(num(r.simSeconds))
                  .arg(num(r.wall));
  if (hz == 10 && which == Frames::Synthetic) {
    using recording::CameraCompression;
    static const FrameCost d1 = frameCost(CameraCompression::Deflate), zlib1 = frameCost(CameraCompression::Deflate, true),
                           lz4 = frameCost(CameraCompression::Lz4), d0 = frameCost(CameraCompression::None);
    behind += QString(" Per frame, the distinct frames written back to back by the same writer: libdeflate 1 "
                      "%1 ms CPU, %2 MB; the peer, HDF5's own shuffle + deflate 1 filters (zlib), %3 ms, %4 MB (CPU ratio "
                      "%5); LZ4 %6 ms, %7 MB; uncompressed %8 ms, %9 MB (raw %10 MB). libdeflate is ~85 % of its "
                      "image writer's CPU (perf): deflate's floor on these frames.")
                  .arg(num(d1.cpuMs))
                  .arg(num(d1.mb))
                  .arg(num(zlib1.cpuMs))
                  .arg(num(zlib1.mb))
                  .arg(num(d1.cpuMs / zlib1.cpuMs))
                  .arg(num(lz4.cpuMs))
                  .arg(num(lz4.mb))
                  .arg(num(d0.cpuMs))
                  .arg(num(d0.mb))
                  .arg(num(kW * kH * 13 / 1e6));
  }
  if (r.stats.dropped || r.stats.errors)
    behind += QString(" Recorder dropped %1, errors %2 (%3).").arg(r.stats.dropped).arg(r.stats.errors).arg(QString::fromStdString(r.recorderError));
  const QString note =
      QString("CPU seconds per second of session (1 = one core) of recording %1 s paced in real time: %2; plus %3 Hz "
              "camera frames (two 640x480 RGB, a 640x480 float32 depth and an RGB segmentation, %16), written by the recorder's camera writer (io/recording/VisionWriter: "
              "/vision_data/continuous_data l_img/r_img/segm/depth/time, one frame per chunk, %15) into a SWMR "
              "file of their own flushed every 0.5 s, in their own thread of the same process. Value = recorder (%4: thread %5 s from "
              "/proc/self/task/<tid>/schedstat + start() %6 s + stop() %7 s) + image writer (%8, "
              "CLOCK_THREAD_CPUTIME_ID, %9 frames, worst frame %10 ms, %11 MB/s on disk). Physics-only "
              "share %4; goal <= 0.10 at 10 Hz (the rate FIVRS recorded at). Recorder backlog seen: <= %12 "
              "states, <= %13 removals in its rings (the producer never waited unless said).%14")
          .arg(num(r.simSeconds))
          .arg(dataLine(c))
          .arg(hz)
          .arg(num(r.recorderCpu / r.simSeconds))
          .arg(num(r.recorderThreadCpu))
          .arg(num(r.startCpu))
          .arg(num(r.stopCpu))
          .arg(num(r.imageCpu / r.simSeconds))
          .arg(r.vision.written)
          .arg(num(r.vision.worstFrameMs))
          .arg(num(r.vision.bytes / 1e6 / r.simSeconds))
          .arg(r.maxStateBacklog)
          .arg(r.maxRemovalBacklog)
          .arg(behind)
          .arg(codecLine(compression))
          .arg(which == Frames::Synthetic ? "rendered-looking synthetic full-field frames (RecordCamera.cpp)"
                                          : "frames the recording cameras rendered of the demo anatomy (bench_cameras.cpp)");
  return {r.share(), "core", "lower", note};
}

Figure sizeRatio() {
  const LiveRun& r = live(10);
  const Capture& c = capture();
  if (!r.error.empty() || r.gzipBytes == 0)
    return {std::nullopt, "ratio", "lower", QString::fromStdString("not measured: " + r.error)};
  const double oursPerMin = r.recordingBytes / r.simSeconds * 60.0 / 1e6;
  const double peerPerMin = r.gzipBytes / r.simSeconds * 60.0 / 1e6;
  const uint64_t fast = unflushedBytes();
  const QString note =
      QString("The recorder's files (%1 file(s), %2 MB for %3 s: %4 MB per simulated minute; recorded in real "
              "time, so committed every 0.2 s as in a session) over a plain layout of the same data: every dataset "
              "read back with readRecording() (%5 poses x2, wrenches, %6 removals, events, burr changes) written as "
              "raw little-endian rows in the schema's types, one array after the other, in one gzip stream at "
              "level 6 (%7 MB per minute; /metadata not counted in the peer). The same data recorded faster than real time, so "
              "committed only a few times: %10 MB, ratio %11 (the difference: chunks written partly filled, after rows "
              "waited through 3 commits, and again when full). Data: %8. Physics only (the 10 Hz frames of "
              "record_cpu_share_10hz add %9 MB per minute: record_size_ratio_vs_gzip6_cameras). Goal < 1.")
          .arg(r.files)
          .arg(num(r.recordingBytes / 1e6))
          .arg(num(r.simSeconds))
          .arg(num(oursPerMin))
          .arg(r.recordedStates)
          .arg(r.recordedRemovals)
          .arg(num(peerPerMin))
          .arg(dataLine(c))
          .arg(num(r.vision.bytes / r.simSeconds * 60.0 / 1e6))
          .arg(num(fast / 1e6))
          .arg(num(double(fast) / double(r.gzipBytes)));
  return {double(r.recordingBytes) / double(r.gzipBytes), "ratio", "lower", note};
}

Figure sizeRatioWithCameras(recording::CameraCompression compression = kDefaultCameras) {
  const LiveRun& r = live(10, compression);
  if (!r.error.empty() || r.gzipBytes == 0 || !r.vision.error.empty() || r.vision.written == 0)
    return {std::nullopt, "ratio", "lower", QString::fromStdString("not measured: " + r.error + " " + r.vision.error)};
  const double peerFrames = gzip6FrameBytes(r.vision.written);
  const double ours = double(r.recordingBytes + r.vision.bytes), peer = double(r.gzipBytes) + peerFrames;
  const QString note =
      QString("record_size_ratio_vs_gzip6 with the %1 camera frames of the same 10 Hz run on both sides: ours the "
              "recorder's files (%2 MB) + the frames' file (%3 MB: %8); the "
              "peer the physics' gzip-6 stream (%4 MB) + every image raw in one gzip-6 stream (%5 MB). %6 MB vs %7 MB "
              "per simulated minute. The frames are rendered-looking synthetic 640x480 images (RecordCamera.cpp). Goal < 1.")
          .arg(r.vision.written)
          .arg(num(r.recordingBytes / 1e6))
          .arg(num(r.vision.bytes / 1e6))
          .arg(num(r.gzipBytes / 1e6))
          .arg(num(peerFrames / 1e6))
          .arg(num(ours / r.simSeconds * 60 / 1e6))
          .arg(num(peer / r.simSeconds * 60 / 1e6))
          .arg(codecLine(compression));
  return {ours / peer, "ratio", "lower", note};
}

// ---------------------------------------------------------------------------------------------
// 20 minutes: the capture 60 times, pushed 60 times faster than real time, with the recorder
// flushing 60 times as often (every 0.2/60 s of wall time), so the files have the flushes (and the
// partly filled chunks rewritten at each) of a real-time session.

struct LongRun {
  double simSeconds = 0, genWall = 0, coldLoad = 0, warmLoad = 0;
  uint64_t bytes = 0, states = 0, removals = 0;
  int files = 0;
  bool evicted = false;
  ProducerResult producer;
  std::string error;
};

bool evictFromCache(const QString& folder) {
  bool all = true;
  for (const QFileInfo& fi : QDir(folder).entryInfoList({"*.h5"}, QDir::Files)) {
    const int fd = ::open(fi.filePath().toLocal8Bit().constData(), O_RDONLY);
    if (fd < 0) {
      all = false;
      continue;
    }
    ::fdatasync(fd);
    all = ::posix_fadvise(fd, 0, 0, POSIX_FADV_DONTNEED) == 0 && all;
    ::close(fd);
  }
  return all;
}

LongRun runLong() {
  LongRun res;
  const Capture& c = capture();
  const int cycles = 60;
  const double speed = 60.0;
  res.simSeconds = cycles * c.seconds;
  QTemporaryDir dir;
  sim::ChannelOptions co;
  co.occupancy = false;
  sim::SimulationChannel channel(co);
  recording::RecorderOptions ro;
  ro.folder = dir.filePath("session").toStdString();
  ro.sessionId = "bench20";
  ro.flushSeconds = recording::RecorderOptions{}.flushSeconds / speed;
  ro.drainMilliseconds = 1;
  {
    recording::SessionRecorder recorder(ro, c.meta, channel);
    if (!recorder.start()) {
      res.error = "recorder did not start: " + recorder.lastError();
      return res;
    }
    const auto start = Clock::now();
    res.producer = produce(channel, c, cycles, speed, start);
    recorder.stop();
    res.genWall = seconds(Clock::now() - start);
    if (!recorder.ok()) res.error = "recorder error: " + recorder.lastError();
  }
  const QString folder = QString::fromStdString(ro.folder);
  res.bytes = folderBytes(folder, &res.files);
  res.evicted = evictFromCache(folder);
  try {
    auto t0 = Clock::now();
    recording::Recording rec = recording::readRecording(ro.folder);
    res.coldLoad = seconds(Clock::now() - t0);
    res.states = rec.drillPoses.size();
    res.removals = rec.removals.size();
    rec = {};
    res.warmLoad = 1e9;
    for (int i = 0; i < 2; ++i) {
      t0 = Clock::now();
      recording::Recording again = recording::readRecording(ro.folder);
      res.warmLoad = std::min(res.warmLoad, seconds(Clock::now() - t0));
    }
  } catch (const std::exception& e) {
    res.error = std::string("readRecording failed: ") + e.what();
  }
  return res;
}

Figure replayLoad() {
  static const LongRun r = runLong();
  const Capture& c = capture();
  if (!r.error.empty() && r.coldLoad == 0)
    return {std::nullopt, "s", "lower", QString::fromStdString("not measured: " + r.error)};
  QString note =
      QString("readRecording() of a %1 min session (%2 batch files, %3 MB; %4 drill poses, %5 removals) after its "
              "files were dropped from the page cache (fdatasync + POSIX_FADV_DONTNEED%6); warm cache: %7 s. "
              "The session is %8 repeated %9 times (time, tick and event_index shifted), generated in %10 s "
              "(%11x real time, the recorder flushing as often per simulated second as in real time). Physics "
              "only (no camera images are recorded). No peer: the figure is the wait before a replay starts.")
          .arg(num(r.simSeconds / 60))
          .arg(r.files)
          .arg(num(r.bytes / 1e6))
          .arg(r.states)
          .arg(r.removals)
          .arg(r.evicted ? "" : "; eviction failed, so possibly warm")
          .arg(num(r.warmLoad))
          .arg(dataLine(c))
          .arg(60)
          .arg(num(r.genWall))
          .arg(num(r.simSeconds / r.genWall));
  if (r.producer.waits > 0)
    note += QString(" While generating, the producer waited %1 times (%2 s) for the recorder.")
                .arg(r.producer.waits)
                .arg(num(r.producer.waitSeconds));
  if (!r.error.empty()) note += " " + QString::fromStdString(r.error);
  return {r.coldLoad, "s", "lower", note};
}

const bool registered = [] {
  new Register("record_cpu_share_10hz", [] { return cpuShare(10); }, Needs::Nothing);
  new Register("record_cpu_share_30hz", [] { return cpuShare(30); }, Needs::Nothing);
  // The same session with frames the recording cameras rendered (needs a display).
  new Register("record_cpu_share_10hz_rendered", [] { return cpuShare(10, kDefaultCameras, Frames::Rendered); });
  new Register("record_cpu_share_30hz_rendered", [] { return cpuShare(30, kDefaultCameras, Frames::Rendered); });
  new Register("record_size_ratio_vs_gzip6", [] { return sizeRatio(); }, Needs::Nothing);
  new Register("record_size_ratio_vs_gzip6_cameras", [] { return sizeRatioWithCameras(); }, Needs::Nothing);
  // The other camera compression, so the choice stays a measurement.
  using recording::CameraCompression;
  static const CameraCompression other =
      kDefaultCameras == CameraCompression::Lz4 ? CameraCompression::Deflate : CameraCompression::Lz4;
  static const QString suffix = QString::fromStdString("_" + recording::compressionName(other));
  new Register("record_cpu_share_10hz" + suffix, [] { return cpuShare(10, other); }, Needs::Nothing);
  new Register("record_size_ratio_vs_gzip6_cameras" + suffix, [] { return sizeRatioWithCameras(other); },
               Needs::Nothing);
  new Register("record_replay_load_s_20min", [] { return replayLoad(); }, Needs::Nothing);
  return true;
}();

}  // namespace
}  // namespace fivrs::bench
