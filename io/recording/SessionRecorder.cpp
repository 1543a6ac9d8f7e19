#include "SessionRecorder.h"

#include <pthread.h>

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "EventText.h"
#include "Hdf5Util.h"
#include "RecordingFile.h"
#include "RecordingSchema.h"
#include "SessionNaming.h"

namespace fivrs::recording {

namespace {
constexpr double kForever = std::numeric_limits<double>::infinity();
}

template <typename T> std::size_t SessionRecorder::Backlog<T>::drainFrom(sim::SpscRing<T>* ring) {
  if (!ring) return 0;
  const std::size_t available = ring->size();
  if (available == 0) return 0;
  const std::size_t old = items.size();
  items.resize(old + available);
  const std::size_t got = ring->popMany(items.data() + old, available);
  items.resize(old + got);
  return got;
}

template <typename T> std::size_t SessionRecorder::Backlog<T>::append(std::vector<T>& more) {
  if (more.empty()) return 0;
  const std::size_t got = more.size();
  items.insert(items.end(), more.begin(), more.end());
  more.clear();
  std::stable_sort(items.begin() + static_cast<std::ptrdiff_t>(next), items.end(),
                   [](const T& a, const T& b) { return a.time < b.time; });
  return got;
}

template <typename T> void SessionRecorder::Backlog<T>::compact() {
  items.erase(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(next));
  next = 0;
}

SessionRecorder::SessionRecorder(RecorderOptions options, RecordingMetadata metadata, sim::SimulationChannel& channel)
    : options_(std::move(options)), meta_(std::move(metadata)), channel_(channel) {
  meta_.batchSeconds = options_.batchSeconds;
  burr_ = options_.initialBurr;
}

SessionRecorder::~SessionRecorder() { stop(); }

bool SessionRecorder::start() {
  if (started_) return false;
  started_ = true;
  QuietHdf5Errors quiet;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::string& given = !options_.sessionId.empty() ? options_.sessionId : meta_.sessionId;
    const std::string wanted = sanitizeSessionId(given.empty() ? defaultSessionId() : given);
    meta_.sessionId = unusedSessionId(options_.folder, wanted);
  }
  fileEnd_ = options_.batchSeconds > 0 ? options_.batchSeconds : kForever;
  watermark_ = channel_.states() ? -kForever : kForever;
  bool ok = false;
  if (!QDir().mkpath(QString::fromStdString(options_.folder)))
    fail("Recording: cannot create the folder " + options_.folder +
         "; the simulation goes on without recording");
  else
    ok = openFile(0.0);
  thread_ = std::thread([this] { run(); });
  return ok;
}

void SessionRecorder::stop() {
  if (!thread_.joinable()) return;
  stopRequested_.store(true, std::memory_order_release);
  thread_.join();
}

std::string SessionRecorder::lastError() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lastError_;
}

std::vector<std::string> SessionRecorder::files() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return files_;
}

std::string SessionRecorder::sessionId() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return meta_.sessionId;
}

RecorderStats SessionRecorder::stats() const {
  RecorderStats s;
  s.states = stats_.states.load();
  s.removals = stats_.removals.load();
  s.restorations = stats_.restorations.load();
  s.events = stats_.events.load();
  s.burrChanges = stats_.burrChanges.load();
  s.gaze = stats_.gaze.load();
  s.cameraFrames = stats_.cameraFrames.load();
  s.pupil = stats_.pupil.load();
  s.dropped = stats_.dropped.load();
  s.errors = stats_.errors.load();
  return s;
}

void SessionRecorder::run() {
  pthread_setname_np(pthread_self(), "fivrs-recorder");
  QuietHdf5Errors quiet;
  using Clock = std::chrono::steady_clock;
  const auto flushEvery = std::chrono::duration<double>(options_.flushSeconds);
  const auto pause = std::chrono::milliseconds(std::max(options_.drainMilliseconds, 1));
  auto lastFlush = Clock::now();
  for (;;) {
    const bool stopping = stopRequested_.load(std::memory_order_acquire);
    const std::size_t got = drain();
    route(false);
    if (stopping) break;
    const auto now = Clock::now();
    if (now - lastFlush >= flushEvery || (file_ && file_->pendingBytes() >= file_->reserveBytes() / 4)) {
      commit();
      lastFlush = now;
    }
    // A large batch means the simulation is running ahead: go again at once.
    if (got < 4096) std::this_thread::sleep_for(pause);
  }
  // The simulation has stopped publishing: take everything that is left.
  for (int pass = 0; pass < 64 && drain() > 0; ++pass) {
  }
  route(true);
  closeFile();
}

std::size_t SessionRecorder::drain() {
  const std::size_t before = states_.items.size();
  std::size_t got = states_.drainFrom(channel_.states());
  if (states_.items.size() > before) watermark_ = std::max(watermark_, states_.items.back().time);
  got += removals_.drainFrom(channel_.removals());
  got += restorations_.drainFrom(channel_.restorations());
  got += events_.drainFrom(channel_.events());
  got += drainGaze();
  got += cameraInput_.takeInto(frames_);
  got += cameraInput_.takePosesInto(cameraPoses_);
  if (sim::SpscRing<sim::OccupancyChange>* ring = channel_.occupancy()) {
    discard_.resize(4096);
    while (ring->popMany(discard_.data(), discard_.size()) > 0) {
    }
  }
  return got;
}

// Merges the backlogs by time, so that each file holds one stretch of simulation time and
// burr changes come out in order. The rings are drained one after another while the simulation
// keeps publishing, so a ring drained later can hold newer items than the states drained first;
// items newer than the newest state (the watermark) wait for the next cycle, which keeps a batch
// boundary clean across groups.
void SessionRecorder::route(bool final) {
  const double limit = routeLimit(final);
  std::size_t routed = 0;
  for (;;) {
    double t = kForever;
    int which = -1;
    if (!states_.empty() && states_.items[states_.next].time < t) t = states_.items[states_.next].time, which = 0;
    if (!removals_.empty() && removals_.items[removals_.next].time < t) t = removals_.items[removals_.next].time, which = 1;
    if (!restorations_.empty() && restorations_.items[restorations_.next].time < t)
      t = restorations_.items[restorations_.next].time, which = 2;
    if (!events_.empty() && events_.items[events_.next].time < t) t = events_.items[events_.next].time, which = 3;
    if (!gaze_.empty() && gaze_.items[gaze_.next].time < t) t = gaze_.items[gaze_.next].time, which = 4;
    if (!pupil_.empty() && pupil_.items[pupil_.next].time < t) t = pupil_.items[pupil_.next].time, which = 5;
    if (!frames_.empty() && frames_.front().time < t) t = frames_.front().time, which = 6;
    if (!cameraPoses_.empty() && cameraPoses_.front().time < t) t = cameraPoses_.front().time, which = 7;
    if (which < 0 || t > limit) break;
    if (t >= fileEnd_) rotate(t);
    switch (which) {
      case 0: deliver(states_.items[states_.next++]); break;
      case 1: deliver(removals_.items[removals_.next++]); break;
      case 2: deliver(restorations_.items[restorations_.next++]); break;
      case 4: deliver(gaze_.items[gaze_.next++]); break;
      case 5: deliver(pupil_.items[pupil_.next++]); break;
      case 6:
        deliver(frames_.front());
        frames_.pop_front();
        break;
      case 7:
        deliver(cameraPoses_.front());
        cameraPoses_.pop_front();
        break;
      default: deliver(events_.items[events_.next++]); break;
    }
    // A burst can be far larger than the file's reserve: commit long before it fills.
    if (++routed % 256 == 0 && file_ && file_->pendingBytes() >= file_->reserveBytes() / 4) commit();
  }
  states_.compact();
  removals_.compact();
  restorations_.compact();
  events_.compact();
  gaze_.compact();
  pupil_.compact();
}

// Eye-tracker samples, taken from gazeInput() (a mutex-guarded queue: several producers).
std::size_t SessionRecorder::drainGaze() {
  gazeInput_.takeInto(gazeTaken_);
  // A sample without a time cannot be placed in any file.
  const auto unusable = [](const auto& s) { return !std::isfinite(s.time); };
  auto& g = gazeTaken_.gaze;
  auto& p = gazeTaken_.pupil;
  const std::size_t before = g.size() + p.size();
  g.erase(std::remove_if(g.begin(), g.end(), unusable), g.end());
  p.erase(std::remove_if(p.begin(), p.end(), unusable), p.end());
  stats_.dropped += before - g.size() - p.size();
  for (const sim::GazeSample& s : g) newestGaze_ = std::max(newestGaze_, s.time);
  for (const sim::PupilSample& s : p) newestGaze_ = std::max(newestGaze_, s.time);
  return gaze_.append(g) + pupil_.append(p);
}

// Items up to this time are routed now. Without gaze: the newest state drained (watermark_).
// With gaze, the rest also wait for the gaze to catch up (it arrives late), but never more than
// gazeLagSeconds, so a tracker that stops sending holds nothing up for long.
double SessionRecorder::routeLimit(bool final) const {
  if (final) return kForever;
  if (!options_.gaze) return watermark_;
  return std::max(std::min(watermark_, newestGaze_), watermark_ - options_.gazeLagSeconds);
}

void SessionRecorder::deliver(const sim::DrillState& s) {
  noteBurr(s.time, s.burrSpec);
  if (!file_) return void(++stats_.dropped);
  file_->add(s);
  ++stats_.states;
}

void SessionRecorder::deliver(const sim::VoxelRemoval& r) {
  if (!file_) return void(++stats_.dropped);
  file_->add(r);
  ++stats_.removals;
}

void SessionRecorder::deliver(const sim::VoxelRestoration& r) {
  if (!file_) return void(++stats_.dropped);
  file_->add(r);
  ++stats_.restorations;
}

void SessionRecorder::deliver(const sim::SimEvent& e) {
  if (e.kind == sim::SimEventKind::BurrChange) noteBurr(e.time, e.burr);
  if (!file_) return void(++stats_.dropped);
  file_->addEvent(e.time, sim::simEventKindName(e.kind), eventValueText(e, meta_), e.value);
  ++stats_.events;
}

void SessionRecorder::deliver(const sim::GazeSample& s) {
  if (!file_ || !file_->add(s)) return void(++stats_.dropped);
  ++stats_.gaze;
}

void SessionRecorder::deliver(const CameraFrame& f) {
  if (!file_ || !file_->add(f)) return void(++stats_.dropped);
  ++stats_.cameraFrames;
}

void SessionRecorder::deliver(const CameraQueue::TimedPose& p) {
  if (!file_) return void(++stats_.dropped);
  file_->addCameraPose(p.time, p.pose);
}

void SessionRecorder::deliver(const sim::PupilSample& s) {
  if (!file_ || !file_->add(s)) return void(++stats_.dropped);
  ++stats_.pupil;
}

// burr_change gets a row whenever the burr differs from the last one, whichever of the state
// stream and the event stream tells first.
void SessionRecorder::noteBurr(double time, const sim::Burr& burr) {
  if (burr_ && *burr_ == burr) return;
  burr_ = burr;
  if (!file_) return void(++stats_.dropped);
  file_->addBurr(time, burr);
  ++stats_.burrChanges;
}

void SessionRecorder::rotate(double time) {
  closeFile();
  const double batch = options_.batchSeconds;
  const double start = std::floor(time / batch) * batch;
  fileEnd_ = start + batch;
  while (fileEnd_ <= time) fileEnd_ += batch;  // rounding
  openFile(start);
}

bool SessionRecorder::openFile(double startTime) {
  const QDir dir(QString::fromStdString(options_.folder));
  FileOptions fileOptions;
  fileOptions.storage = options_.storage;
  fileOptions.swmr = options_.swmr;
  fileOptions.reserveBytes = options_.reserveBytes;
  fileOptions.gaze = options_.gaze;
  fileOptions.cameraWidth = options_.cameraWidth;
  fileOptions.cameraHeight = options_.cameraHeight;
  fileOptions.cameraCompression = options_.cameraCompression;
  fileOptions.camera = options_.camera;
  if (options_.cameraWidth > 0 && options_.cameraHeight > 0) {
    fileOptions.camera.width = options_.cameraWidth;
    fileOptions.camera.height = options_.cameraHeight;
    fileOptions.camera.imagesRecorded = true;
  }
  // An index whose file exists belongs to someone else (the id was free at start()): skip it
  // rather than overwrite it.
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const int index = nextIndex_++;
    const std::string path =
        dir.filePath(QString::fromStdString(batchFileName(meta_.sessionId, index))).toStdString();
    if (QFileInfo::exists(QString::fromStdString(path))) continue;
    try {
      file_ = std::make_unique<RecordingFile>(path, meta_, index, fileOptions);
    } catch (const std::exception& e) {
      fail(std::string("Recording: ") + e.what() +
           "; the simulation goes on, and recording resumes with the next batch file if it can");
      return false;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      files_.push_back(path);
    }
    // Each file is self-describing: it starts with the burr that is mounted.
    if (burr_) {
      file_->addBurr(startTime, *burr_);
      ++stats_.burrChanges;
    }
    return true;
  }
  fail("Recording: no free file name for session " + meta_.sessionId + " in " + options_.folder);
  return false;
}

void SessionRecorder::commit() {
  if (!file_) return;
  try {
    file_->commit();
  } catch (const RecordingSpaceError& e) {
    // Everything so far is flushed and the file still has room to close: keep it whole.
    closeFile();
    fail(std::string("Recording: disk full: ") + e.what() +
         "; the file is closed with what it has, the simulation goes on, and recording resumes with "
         "the next batch file if there is room");
  } catch (const std::exception& e) {
    fail(std::string("Recording: ") + e.what() +
         "; the simulation goes on, and recording resumes with the next batch file if it can");
  }
}

void SessionRecorder::closeFile() {
  if (!file_) return;
  try {
    file_->close();
  } catch (const std::exception& e) {
    fail(std::string("Recording: ") + e.what());
  }
  file_.reset();
}

void SessionRecorder::fail(const std::string& message) {
  ++stats_.errors;
  if (file_) {
    // Dropped rows are counted roughly: what was buffered since the last write.
    stats_.dropped += file_->pendingRows();
    file_->abandon();
    file_.reset();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    lastError_ = message;
  }
  if (options_.onError) options_.onError(message);
}

}  // namespace fivrs::recording
