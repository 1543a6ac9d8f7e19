// Recording figures (io/recording):
//   record_cpu_share_10hz, record_cpu_share_30hz: CPU of the recording (one core = 1) while a
//       session is recorded in real time: 1 kHz poses + forces, removals and events from a real
//       drilling run, plus two 640x480 RGB images, a depth and a segmentation image per frame at
//       10 Hz (FIVRS's rate) or 30 Hz. The recorder has no camera path yet, so the images are
//       written by this file's own writer, modelled on the recorder (see VisionWriter).
//   record_size_ratio_vs_gzip6: the recorder's bytes per simulated minute over the same data
//       written plainly (raw little-endian arrays, one gzip-6 stream).
//   record_replay_load_s_20min: readRecording() of a 20-minute session.
//
// Where the data comes from: 20 s of the real simulation (DrillSimulation, 4 mm cutting burr
// stroking over a 20 mm bone block at 0.1 mm voxels, with device-like jitter on the goal) is run
// once and captured from a SimulationChannel; the live runs replay it tick by tick into the
// recorder's channel in real time, the 20-minute session repeats it 60 times (time, tick and
// event_index shifted), faster than real time.
//
// How the recorder's CPU is measured: its thread names itself "fivrs-recorder"; its CPU time is
// read from /proc/self/task/<tid>/schedstat (nanoseconds on the CPU) just before stop(); what
// stop() costs after that (the last drain, closing the file: the thread is gone then) is the
// process CPU clock across stop() minus the calling thread's own; start() (creating the first
// file, on the caller) is the caller's thread CPU clock across it. The image writer and the
// producer measure their own threads with CLOCK_THREAD_CPUTIME_ID.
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
#include "io/recording/Hdf5Util.h"
#include "io/recording/SessionReader.h"
#include "io/recording/SessionRecorder.h"
#include "sim/DrillSimulation.h"

namespace fivrs::bench {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

double clockSeconds(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
double threadCpu() { return clockSeconds(CLOCK_THREAD_CPUTIME_ID); }
// Includes threads that have exited.
double processCpu() { return clockSeconds(CLOCK_PROCESS_CPUTIME_ID); }

// The id of this process's thread called `name` (its comm), 0 when there is none.
pid_t findThread(const std::string& name) {
  const QStringList tasks = QDir("/proc/self/task").entryList(QDir::Dirs | QDir::NoDotAndDotDot);
  for (const QString& t : tasks) {
    std::ifstream comm(("/proc/self/task/" + t + "/comm").toStdString());
    std::string c;
    if (std::getline(comm, c) && c == name) return static_cast<pid_t>(t.toInt());
  }
  return 0;
}

// CPU seconds of thread `tid` of this process; negative when it cannot be read (thread gone).
double taskCpu(pid_t tid) {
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

uint64_t folderBytes(const QString& folder, int* files = nullptr) {
  uint64_t total = 0;
  int n = 0;
  for (const QFileInfo& fi : QDir(folder).entryInfoList({"*.h5"}, QDir::Files)) {
    total += static_cast<uint64_t>(fi.size());
    ++n;
  }
  if (files) *files = n;
  return total;
}

// ---------------------------------------------------------------------------------------------
// 20 s of the real simulation, captured tick by tick.

struct Capture {
  double seconds = 0;
  std::vector<sim::DrillState> states;
  std::vector<sim::VoxelRemoval> removals;
  std::vector<sim::SimEvent> events;
  std::vector<std::size_t> removalStart, eventStart;  // per tick, size = ticks + 1
  recording::RecordingMetadata meta;
  double removalsPerSecond() const { return double(removals.size()) / seconds; }
};

// A 20 mm bone cube at 0.1 mm (8 M voxels) with a facial-nerve bar 1.5 mm under the top face.
std::shared_ptr<Dataset> boneBlock() {
  const int n = 200;
  const double h = 0.1;
  ImageGeometry g;
  g.dims = {n, n, n};
  g.spacing = {h, h, h};
  auto d = std::make_shared<Dataset>();
  d->id = d->name = "bench-record-block";
  d->segmentation = std::make_shared<Segmentation>(g, 1);
  d->image = d->segmentation->layerPtr(0);
  uint8_t* lab = d->segmentation->layer(0).data<uint8_t>();
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        lab[g.linearIndex(i, j, k)] = std::hypot(j * h - 9.0, k * h - 18.4) < 0.6 ? 2 : 1;
  Segment bone;
  bone.name = "Bone";
  bone.labelValue = 1;
  Segment nerve;
  nerve.name = "Facial nerve";
  nerve.labelValue = 2;
  nerve.critical = true;
  d->segmentation->segments() = {bone, nerve};
  return d;
}

// Strokes back and forth along x over the top face (z = 20) at 6 mm/s, 0.5 mm deep, stepping
// over in y; a 1 s pause with the drill off and lifted at 12 s; ~10 um / 0.01 rad device jitter.
sim::DrillInput strokeInput(double t, std::mt19937& rng) {
  std::normal_distribution<double> jitter(0.0, 1.0);
  const double r = 2.0, top = 20.0, depth = 0.5, v = 6.0, x0 = 3.0, x1 = 17.0;
  const double strokeTime = (x1 - x0) / v;
  sim::DrillInput in;
  Vec3 tip{x0, 3.0, top + r + 1.0};
  const bool pause = t >= 12.0 && t < 13.0;
  in.drillOn = t >= 0.5 && !pause;
  in.speed = in.drillOn ? 1.0 : 0.0;
  if (t >= 0.5) {
    const double s = (t - 0.5) / strokeTime;
    const int stroke = static_cast<int>(s);
    const double u = s - stroke;
    tip[0] = stroke % 2 == 0 ? x0 + (x1 - x0) * u : x1 - (x1 - x0) * u;
    tip[1] = 3.0 + 1.5 * std::fmod(stroke + u, 9.0);
    tip[2] = pause ? top + r + 1.0 : top + r - depth - 0.25 * (stroke / 9);
  }
  for (double& c : tip) c += 0.01 * jitter(rng);
  const Vec3 axis{0.25 + 0.01 * jitter(rng), 0.1 + 0.01 * jitter(rng), 1.0};
  in.goal = sim::Pose::fromTipAndAxis(tip, axis);
  return in;
}

const Capture& capture() {
  static const Capture c = [] {
    Capture out;
    out.seconds = 20.0;
    const auto block = boneBlock();
    out.meta = recording::RecordingMetadata::fromDataset(*block, std::string(64, '0'), "bench");
    sim::DrillSimulation simulation(*block);
    simulation.setBurr({4.0, sim::BurrType::Cutting});
    sim::ChannelOptions co;
    co.occupancy = false;
    auto channel = std::make_shared<sim::SimulationChannel>(co);
    simulation.subscribe(channel);
    std::mt19937 rng(11);
    const int ticks = static_cast<int>(std::lround(out.seconds * 1000.0));
    auto take = [&] {
      sim::VoxelRemoval r;
      while (channel->removals()->pop(r)) out.removals.push_back(r);
      sim::SimEvent e;
      while (channel->events()->pop(e)) out.events.push_back(e);
      sim::DrillState s;
      while (channel->states()->pop(s)) out.states.push_back(s);
      sim::VoxelRestoration q;
      while (channel->restorations()->pop(q)) {
      }
    };
    for (int n = 0; n < ticks; ++n) {
      out.removalStart.push_back(out.removals.size());
      out.eventStart.push_back(out.events.size());
      simulation.step(strokeInput(n / 1000.0, rng));
      take();
    }
    simulation.finish();
    take();
    out.removalStart.push_back(out.removals.size());
    out.eventStart.push_back(out.events.size());
    out.states.resize(std::min<std::size_t>(out.states.size(), ticks));
    return out;
  }();
  return c;
}

// Pushes `cycles` repetitions of the capture, in tick order (removals and events of a tick, then
// its state, as the haptic thread publishes), `speed` times real time (0: as fast as the rings
// take them). A full ring is waited on; the waits are counted.
struct ProducerResult {
  double cpu = 0, wall = 0, waitSeconds = 0;
  uint64_t states = 0, removals = 0, events = 0, waits = 0;
};

ProducerResult produce(sim::SimulationChannel& channel, const Capture& c, int cycles, double speed,
                       Clock::time_point start) {
  ProducerResult res;
  const double cpu0 = threadCpu();
  auto put = [&](auto* ring, const auto& value) {
    if (ring->push(value)) return;
    ++res.waits;
    const auto t0 = Clock::now();
    while (!ring->push(value)) std::this_thread::sleep_for(std::chrono::microseconds(200));
    res.waitSeconds += seconds(Clock::now() - t0);
  };
  const std::size_t ticks = c.states.size();
  const uint64_t removalsPerCycle = c.removals.size();
  std::this_thread::sleep_until(start);
  for (int cycle = 0; cycle < cycles; ++cycle) {
    const double t0 = cycle * c.seconds;
    for (std::size_t n = 0; n < ticks; ++n) {
      sim::DrillState s = c.states[n];
      s.time += t0;
      s.tick += static_cast<uint64_t>(cycle) * ticks;
      if (speed > 0) {
        const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s.time / speed));
        // Faster than real time: wake up once per millisecond and push what is due.
        if (Clock::now() < due) std::this_thread::sleep_until(speed > 1 ? due + std::chrono::milliseconds(1) : due);
      }
      for (std::size_t q = c.removalStart[n]; q < c.removalStart[n + 1]; ++q) {
        sim::VoxelRemoval r = c.removals[q];
        r.time += t0;
        r.eventIndex += static_cast<uint64_t>(cycle) * removalsPerCycle;
        put(channel.removals(), r);
        ++res.removals;
      }
      for (std::size_t q = c.eventStart[n]; q < c.eventStart[n + 1]; ++q) {
        sim::SimEvent e = c.events[q];
        e.time += t0;
        put(channel.events(), e);
        ++res.events;
      }
      put(channel.states(), s);
      ++res.states;
    }
  }
  res.wall = seconds(Clock::now() - start);
  res.cpu = threadCpu() - cpu0;
  return res;
}

// ---------------------------------------------------------------------------------------------
// Camera frames: what the FIVRS simulator recorded per frame (INTERFACES.md /vision_data:
// l_img, r_img, segm (H,W,3) uint8, depth (H,W) float32 mm). Rendered-looking synthetic frames:
// a shaded, textured bone surface with a drilled groove, the nerve showing through it, a sinus,
// drapes around the opening, and the burr and its shaft moving from frame to frame.

constexpr int kW = 640, kH = 480;

struct Frame {
  std::vector<uint8_t> left, right, segm;  // kH * kW * 3
  std::vector<float> depth;                // kH * kW
};

double hash2(int x, int y) {
  uint32_t h = static_cast<uint32_t>(x) * 374761393u + static_cast<uint32_t>(y) * 668265263u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return double((h ^ (h >> 16)) & 0xffff) / 65535.0;
}
double valueNoise(double x, double y) {
  const int xi = static_cast<int>(std::floor(x)), yi = static_cast<int>(std::floor(y));
  const double fx = x - xi, fy = y - yi;
  const double sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  const double a = hash2(xi, yi), b = hash2(xi + 1, yi), c = hash2(xi, yi + 1), d = hash2(xi + 1, yi + 1);
  return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sy;
}

Frame renderFrame(int index) {
  Frame f;
  f.left.resize(std::size_t(kW) * kH * 3);
  f.right.resize(f.left.size());
  f.segm.resize(f.left.size());
  f.depth.resize(std::size_t(kW) * kH);
  const double phase = 0.4 * index;
  const double bx = 16 + 6 * std::sin(phase), by = 12 + 4 * std::cos(0.7 * phase), br = 2.0;
  auto groove = [](double x, double y) { return y - (12 + 3 * std::sin(0.3 * x)); };
  auto height = [&](double x, double y) {
    const double g = groove(x, y);
    return 1.5 * std::sin(0.35 * x) * std::cos(0.27 * y) + 0.4 * valueNoise(0.8 * x, 0.8 * y) -
           1.8 * std::exp(-g * g / 6.0) - 1.2 * std::exp(-((x - bx) * (x - bx) + (y - by) * (y - by)) / 4.0);
  };
  const double lx = -0.4, ly = -0.5, lz = 0.77;  // light direction
  for (int eye = 0; eye < 2; ++eye) {
    std::vector<uint8_t>& img = eye == 0 ? f.left : f.right;
    const double shift = eye == 0 ? 0.0 : 0.8;  // stereo disparity, mm
    for (int v = 0; v < kH; ++v)
      for (int u = 0; u < kW; ++u) {
        const double x = (u - 320) / 20.0 + 16 + shift, y = (v - 240) / 20.0 + 12;
        const std::size_t p = std::size_t(v) * kW + u;
        double rgb[3];
        uint8_t label[3];
        float depth;
        const double ex = (u - 320) / 300.0, ey = (v - 240) / 220.0;
        const double dx = x - bx, dy = y - by;
        const double shaftT = std::clamp((dx * 0.8 + dy * -0.6), 0.0, 20.0);
        const double shaftD = std::hypot(dx - 0.8 * shaftT, dy + 0.6 * shaftT);
        if (dx * dx + dy * dy < br * br) {  // the burr: a shiny sphere
          const double nz = std::sqrt(1 - (dx * dx + dy * dy) / (br * br)), nx = dx / br, ny = dy / br;
          const double diff = std::max(0.0, nx * lx + ny * ly + nz * lz);
          const double spec = std::pow(std::max(0.0, 2 * diff * nz - lz), 20);
          for (int c = 0; c < 3; ++c) rgb[c] = 0.7 * (0.2 + 0.8 * diff) + 0.3 * spec;
          label[0] = label[1] = label[2] = 128;
          depth = float(100.0 - 2.0 - br * nz);
        } else if (shaftT > 0 && shaftD < 0.5) {  // the shaft
          const double s = 0.5 + 0.4 * (0.5 - shaftD);
          rgb[0] = rgb[1] = s;
          rgb[2] = s * 1.05;
          label[0] = label[1] = label[2] = 160;
          depth = float(95.0 - 0.2 * shaftT);
        } else if (ex * ex + ey * ey < 1.0) {  // bone in the opening
          const double h = height(x, y);
          const double hx = (height(x + 0.05, y) - height(x - 0.05, y)) / 0.1;
          const double hy = (height(x, y + 0.05) - height(x, y - 0.05)) / 0.1;
          const double n = std::sqrt(hx * hx + hy * hy + 1);
          const double diff = std::max(0.0, (-hx * lx - hy * ly + lz) / n);
          const double tex = 0.88 + 0.12 * valueNoise(3 * x, 3 * y);
          double alb[3] = {0.93 * tex, 0.87 * tex, 0.72 * tex};
          const double g = groove(x, y);
          const bool nerve = std::fabs(g) < 0.6 && x > 8 && x < 26;
          const bool sinus = (x - 26) * (x - 26) + (y - 6) * (y - 6) < 9;
          if (nerve) alb[0] = 0.95, alb[1] = 0.85, alb[2] = 0.35;
          if (sinus) alb[0] = 0.45, alb[1] = 0.35, alb[2] = 0.6;
          const double spec = 0.15 * std::pow(diff, 12);
          for (int c = 0; c < 3; ++c) rgb[c] = alb[c] * (0.25 + 0.75 * diff) + spec;
          const uint8_t bone[3] = {230, 216, 166}, nv[3] = {255, 255, 0}, sv[3] = {0, 0, 255};
          std::memcpy(label, nerve ? nv : sinus ? sv : bone, 3);
          depth = float(100.0 - h);
        } else {  // drapes
          const double s = 0.12 + 0.05 * valueNoise(0.3 * x, 0.3 * y);
          rgb[0] = s * 0.5;
          rgb[1] = s;
          rgb[2] = s * 0.7;
          label[0] = label[1] = label[2] = 0;
          depth = 105.0f;
        }
        for (int c = 0; c < 3; ++c) img[p * 3 + c] = static_cast<uint8_t>(std::clamp(rgb[c], 0.0, 1.0) * 255.0 + 0.5);
        if (eye == 0) {
          std::memcpy(&f.segm[p * 3], label, 3);
          f.depth[p] = depth;
        }
      }
  }
  return f;
}

const std::vector<Frame>& frames() {
  static const std::vector<Frame> all = [] {
    std::vector<Frame> v;
    for (int i = 0; i < 12; ++i) v.push_back(renderFrame(i));
    return v;
  }();
  return all;
}

// Writes frames the way the recorder writes its rows (there is no camera path in it yet): an HDF5
// file in SWMR mode (libver latest, every dataset created first), extendable chunked datasets
// with the recorder's compression (StorageLayout: deflate 4 + shuffle), one frame per chunk,
// flushed every 0.5 s of wall time.
class VisionWriter {
 public:
  explicit VisionWriter(const std::string& path,
                        recording::ColumnLayout layout = recording::StorageLayout{}.continuous) {
    file_ = H5::H5File(path, H5F_ACC_EXCL, H5::FileCreatPropList::DEFAULT, recording::fileAccess(true));
    H5::Group g = recording::ensureGroup(file_, "/vision_data/continuous_data");
    left_ = create(g, "l_img", H5::PredType::NATIVE_UINT8, 3, layout);
    right_ = create(g, "r_img", H5::PredType::NATIVE_UINT8, 3, layout);
    segm_ = create(g, "segm", H5::PredType::NATIVE_UINT8, 3, layout);
    depth_ = create(g, "depth", H5::PredType::NATIVE_FLOAT, 0, layout);
    const hsize_t dims[1] = {0}, maxDims[1] = {H5S_UNLIMITED}, chunk[1] = {layout.chunkRows};
    H5::DSetCreatPropList p;
    p.setChunk(1, chunk);
    if (layout.shuffle && layout.gzipLevel > 0) p.setShuffle();
    if (layout.gzipLevel > 0) p.setDeflate(layout.gzipLevel);
    time_ = g.createDataSet("time", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, dims, maxDims), p);
    if (H5Fstart_swmr_write(file_.getId()) < 0) throw std::runtime_error("H5Fstart_swmr_write failed");
  }
  void write(double time, const Frame& f) {
    append(left_, f.left.data(), H5::PredType::NATIVE_UINT8, 3);
    append(right_, f.right.data(), H5::PredType::NATIVE_UINT8, 3);
    append(segm_, f.segm.data(), H5::PredType::NATIVE_UINT8, 3);
    append(depth_, f.depth.data(), H5::PredType::NATIVE_FLOAT, 0);
    const hsize_t n[1] = {rows_ + 1}, start[1] = {rows_}, one[1] = {1};
    time_.extend(n);
    H5::DataSpace fs = time_.getSpace();
    fs.selectHyperslab(H5S_SELECT_SET, one, start);
    time_.write(&time, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, one), fs);
    ++rows_;
  }
  void flush() { file_.flush(H5F_SCOPE_GLOBAL); }
  void close() {
    left_.close();
    right_.close();
    segm_.close();
    depth_.close();
    time_.close();
    file_.close();
  }

 private:
  static H5::DataSet create(H5::Group& g, const char* name, const H5::DataType& type, hsize_t channels,
                            const recording::ColumnLayout& layout) {
    const int rank = channels ? 4 : 3;
    const hsize_t dims[4] = {0, kH, kW, channels}, maxDims[4] = {H5S_UNLIMITED, kH, kW, channels};
    const hsize_t chunk[4] = {1, kH, kW, channels};
    H5::DSetCreatPropList p;
    p.setChunk(rank, chunk);
    if (layout.shuffle && layout.gzipLevel > 0) p.setShuffle();
    if (layout.gzipLevel > 0) p.setDeflate(layout.gzipLevel);
    p.setFillTime(H5D_FILL_TIME_ALLOC);
    return g.createDataSet(name, type, H5::DataSpace(rank, dims, maxDims), p);
  }
  void append(H5::DataSet& d, const void* data, const H5::DataType& type, hsize_t channels) {
    const int rank = channels ? 4 : 3;
    const hsize_t n[4] = {rows_ + 1, kH, kW, channels}, start[4] = {rows_, 0, 0, 0}, count[4] = {1, kH, kW, channels};
    d.extend(n);
    H5::DataSpace fs = d.getSpace();
    fs.selectHyperslab(H5S_SELECT_SET, count, start);
    d.write(data, type, H5::DataSpace(rank, count), fs);
  }
  H5::H5File file_;
  H5::DataSet left_, right_, segm_, depth_, time_;
  hsize_t rows_ = 0;
};

struct VisionResult {
  double cpu = 0, worstFrameMs = 0;
  int written = 0, late = 0;
  uint64_t bytes = 0;
  std::string error;
};

VisionResult writeVision(const std::string& path, double rateHz, double duration, Clock::time_point start) {
  VisionResult res;
  const double cpu0 = threadCpu();
  try {
    recording::QuietHdf5Errors quiet;
    VisionWriter w(path);
    const auto& all = frames();
    const int count = static_cast<int>(std::lround(duration * rateHz));
    auto lastFlush = start;
    std::this_thread::sleep_until(start);
    for (int n = 0; n < count; ++n) {
      const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(n / rateHz));
      std::this_thread::sleep_until(due);
      const auto t0 = Clock::now();
      if (seconds(t0 - due) > 1.0 / rateHz) ++res.late;  // a whole frame period behind
      w.write(n / rateHz, all[std::size_t(n) % all.size()]);
      if (t0 - lastFlush >= std::chrono::milliseconds(500)) {
        w.flush();
        lastFlush = t0;
      }
      res.worstFrameMs = std::max(res.worstFrameMs, 1e3 * seconds(Clock::now() - t0));
      ++res.written;
    }
    w.close();
  } catch (const H5::Exception& e) {
    res.error = recording::hdf5ErrorText(e);
  } catch (const std::exception& e) {
    res.error = e.what();
  }
  res.cpu = threadCpu() - cpu0;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) res.bytes = static_cast<uint64_t>(st.st_size);
  return res;
}

// What a frame costs with another compression: the distinct frames written back to back (not
// paced) by the same writer; CPU ms and bytes per frame.
struct FrameCost {
  double cpuMs = 0, mb = 0;
};

FrameCost frameCost(int level) {
  QTemporaryDir dir;
  const auto& all = frames();
  const std::string path = dir.filePath("f.h5").toStdString();
  FrameCost res;
  const double cpu0 = threadCpu();
  try {
    recording::QuietHdf5Errors quiet;
    VisionWriter w(path, {1, level, level > 0});
    for (std::size_t n = 0; n < all.size(); ++n) w.write(double(n), all[n]);
    w.close();
  } catch (const std::exception&) {
    return {};
  }
  res.cpuMs = 1e3 * (threadCpu() - cpu0) / double(all.size());
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) res.mb = double(st.st_size) / 1e6 / double(all.size());
  return res;
}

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

LiveRun runLive(double imageHz) {
  LiveRun res;
  const Capture& c = capture();
  frames();  // rendered before anything is timed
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
    res.vision = writeVision(dir.filePath("bench_vision.h5").toStdString(), imageHz, c.seconds, start);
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

// The same 20 s recorded as fast as the recorder takes it (so flushed only a few times): how much of
// the real-time file is the partly filled chunks that every 0.5 s flush rewrites.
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

const LiveRun& live(int hz) {
  static std::optional<LiveRun> at10, at30;
  std::optional<LiveRun>& slot = hz == 10 ? at10 : at30;
  if (!slot) slot = runLive(hz);
  return *slot;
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

Figure cpuShare(int hz) {
  const LiveRun& r = live(hz);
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
  if (hz == 10) {
    static const FrameCost d1 = frameCost(1), d0 = frameCost(0);
    behind += QString(" Per frame, written back to back by the same writer: deflate 4 + shuffle %1 ms CPU, %2 MB; "
                      "deflate 1 + shuffle %3 ms, %4 MB; uncompressed %5 ms, %6 MB (raw %7 MB).")
                  .arg(num(1e3 * r.imageCpu / std::max(1, r.vision.written)))
                  .arg(num(r.vision.bytes / 1e6 / std::max(1, r.vision.written)))
                  .arg(num(d1.cpuMs))
                  .arg(num(d1.mb))
                  .arg(num(d0.cpuMs))
                  .arg(num(d0.mb))
                  .arg(num(kW * kH * 13 / 1e6));
  }
  if (r.stats.dropped || r.stats.errors)
    behind += QString(" Recorder dropped %1, errors %2 (%3).").arg(r.stats.dropped).arg(r.stats.errors).arg(QString::fromStdString(r.recorderError));
  const QString note =
      QString("CPU seconds per second of session (1 = one core) of recording %1 s paced in real time: %2; plus %3 Hz "
              "camera frames (two 640x480 RGB, a 640x480 float32 depth and an RGB segmentation, rendered-looking "
              "synthetic frames). The recorder has no camera path yet, so the frames are written by the "
              "benchmark's own writer modelled on the recorder (SWMR HDF5 file, /vision_data/continuous_data "
              "l_img/r_img/segm/depth/time, one frame per chunk, the recorder's deflate 4 + shuffle, flushed every "
              "0.5 s), in its own thread of the same process. Value = recorder (%4: thread %5 s from "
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
          .arg(behind);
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
              "time, so flushed every 0.5 s as in a session) over a plain layout of the same data: every dataset "
              "read back with readRecording() (%5 poses x2, wrenches, %6 removals, events, burr changes) written as "
              "raw little-endian rows in the schema's types, one array after the other, in one gzip stream at "
              "level 6 (%7 MB per minute; /metadata not counted in the peer). The same data recorded faster than real time, so "
              "flushed only a few times: %10 MB, ratio %11 (each 0.5 s flush rewrites the partly filled compressed "
              "chunks). Data: %8. Physics only: the recorder "
              "records no camera images yet (the 10 Hz frames of record_cpu_share_10hz take %9 MB per minute "
              "with deflate 4 per frame). Goal < 1.")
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

// ---------------------------------------------------------------------------------------------
// 20 minutes: the capture 60 times, pushed 60 times faster than real time, with the recorder
// flushing 60 times as often (every 0.5/60 s of wall time), so the files have the flushes (and the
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
  ro.flushSeconds = 0.5 / speed;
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
  new Register("record_size_ratio_vs_gzip6", [] { return sizeRatio(); }, Needs::Nothing);
  new Register("record_replay_load_s_20min", [] { return replayLoad(); }, Needs::Nothing);
  return true;
}();

}  // namespace
}  // namespace fivrs::bench
