#pragma once
// The pieces of the recording benchmarks (bench_record.cpp): CPU clocks, the captured
// simulation run that feeds the recorder, and the camera frames written beside it.
#include <fcntl.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include <zlib.h>

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "Benchmark.h"
#include "core/CameraFrame.h"
#include "io/recording/ChunkCompressor.h"
#include "io/recording/Hdf5Util.h"
#include "io/recording/SessionReader.h"
#include "io/recording/SessionRecorder.h"
#include "sim/DrillSimulation.h"

namespace fivrs::bench::record {

using Clock = std::chrono::steady_clock;

inline double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

inline double clockSeconds(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
inline double threadCpu() { return clockSeconds(CLOCK_THREAD_CPUTIME_ID); }
// Includes threads that have exited.
inline double processCpu() { return clockSeconds(CLOCK_PROCESS_CPUTIME_ID); }

// The id of this process's thread called `name` (its comm), 0 when there is none.
inline pid_t findThread(const std::string& name) {
  const QStringList tasks = QDir("/proc/self/task").entryList(QDir::Dirs | QDir::NoDotAndDotDot);
  for (const QString& t : tasks) {
    std::ifstream comm(("/proc/self/task/" + t + "/comm").toStdString());
    std::string c;
    if (std::getline(comm, c) && c == name) return static_cast<pid_t>(t.toInt());
  }
  return 0;
}

// CPU seconds of thread `tid` of this process; negative when it cannot be read (thread gone).
inline double taskCpu(pid_t tid) {
  const std::string base = "/proc/self/task/" + std::to_string(tid);
  {
    std::ifstream f(base + "/schedstat");
    unsigned long long ns = 0;
    if (f >> ns) return 1e-9 * double(ns);
  }
  // Without schedstat: utime + stime from stat, in clock ticks.
  std::ifstream f(base + "/stat");
  std::string line;
  if (!std::getline(f, line)) return -1.0;
  const auto close = line.rfind(')');
  if (close == std::string::npos) return -1.0;
  std::istringstream rest(line.substr(close + 2));
  std::string field;
  unsigned long long utime = 0, stime = 0;
  for (int n = 3; n <= 15 && rest >> field; ++n) {
    if (n == 14) utime = std::stoull(field);
    if (n == 15) stime = std::stoull(field);
  }
  return double(utime + stime) / double(sysconf(_SC_CLK_TCK));
}

inline uint64_t folderBytes(const QString& folder, int* files = nullptr) {
  uint64_t total = 0;
  int n = 0;
  for (const QFileInfo& fi : QDir(folder).entryInfoList({"*.h5"}, QDir::Files)) {
    total += static_cast<uint64_t>(fi.size());
    ++n;
  }
  if (files) *files = n;
  return total;
}


// 20 s of the real simulation, captured tick by tick (RecordCapture.cpp).
struct Capture {
  double seconds = 0;
  std::vector<sim::DrillState> states;
  std::vector<sim::VoxelRemoval> removals;
  std::vector<sim::SimEvent> events;
  std::vector<std::size_t> removalStart, eventStart;  // per tick, size = ticks + 1
  recording::RecordingMetadata meta;
  double removalsPerSecond() const { return double(removals.size()) / seconds; }
};
const Capture& capture();

// Pushes `cycles` repetitions of the capture, in tick order, `speed` times real time (0: as fast
// as the rings take them). A full ring is waited on; the waits are counted.
struct ProducerResult {
  double cpu = 0, wall = 0, waitSeconds = 0;
  uint64_t states = 0, removals = 0, events = 0, waits = 0;
};
ProducerResult produce(sim::SimulationChannel& channel, const Capture& c, int cycles, double speed,
                       Clock::time_point start);

// Camera frames written beside the recording (RecordCamera.cpp): 640x480, as FIVRS recorded.
constexpr int kW = 640, kH = 480;
struct VisionResult {
  double cpu = 0, worstFrameMs = 0;
  int written = 0, late = 0;
  uint64_t bytes = 0;
  std::string error;
};
// Writes `frames` (cycled through) at `rateHz` from `start` for `duration` s, as the recorder does.
VisionResult writeVision(const std::string& path, double rateHz, double duration, Clock::time_point start,
                         recording::CameraCompression compression, const std::vector<CameraFrame>& frames);
// The synthetic, full-field frames (rendered once, on the first call).
const std::vector<CameraFrame>& syntheticFrames();
// Frames the recording cameras rendered of the demo (bench_cameras.cpp); empty, with *why, when
// there is no display or the capture failed.
const std::vector<CameraFrame>& renderedCameraFrames(std::string* why);
struct FrameCost {
  double cpuMs = 0, mb = 0;
};
FrameCost frameCost(recording::CameraCompression compression, bool viaHdf5 = false);
// The same for other frames (bench_cameras: frames the recording cameras rendered).
FrameCost frameCostOf(std::vector<CameraFrame> frames, recording::CameraCompression compression, bool viaHdf5 = false);
// Bytes of `frames` written frames in the peer layout: each image raw, in one gzip-6 stream (the
// frames cycle through the distinct ones, each compressed once).
double gzip6FrameBytes(int frames);

}  // namespace fivrs::bench::record
