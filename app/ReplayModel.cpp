#include "ReplayModel.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <stdexcept>

#include "io/replay/ReplayCarving.h"
#include "io/recording/SessionReader.h"

namespace fivrs {

namespace {

// The sample at or after t and the weight of it against the one before (0: the one before).
template <typename Sample> std::pair<std::size_t, double> bracket(const std::vector<Sample>& s, double t) {
  const auto it = std::lower_bound(s.begin(), s.end(), t, [](const Sample& a, double v) { return a.time < v; });
  const auto i = static_cast<std::size_t>(it - s.begin());
  if (i == 0) return {0, 1.0};
  if (i == s.size()) return {s.size() - 1, 1.0};
  const double span = s[i].time - s[i - 1].time;
  return {i, span > 0 ? (t - s[i - 1].time) / span : 1.0};
}

Vec3 mix(const Vec3& a, const Vec3& b, double w) {
  return {a[0] + (b[0] - a[0]) * w, a[1] + (b[1] - a[1]) * w, a[2] + (b[2] - a[2]) * w};
}

// Normalised linear interpolation of unit quaternions: at the haptic rate consecutive rotations
// are nearly equal, where it is as good as slerp. q and -q are the same rotation: take the near one.
sim::Quat nlerp(const sim::Quat& a, const sim::Quat& b, double w) {
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const double s = dot < 0 ? -1.0 : 1.0;
  sim::Quat q;
  double norm = 0;
  for (int c = 0; c < 4; ++c) {
    q[std::size_t(c)] = a[std::size_t(c)] * (1 - w) + s * b[std::size_t(c)] * w;
    norm += q[std::size_t(c)] * q[std::size_t(c)];
  }
  if (norm <= 0) return a;
  for (double& c : q) c /= std::sqrt(norm);
  return q;
}

std::optional<sim::Pose> poseAt(const std::vector<recording::PoseSample>& samples, double t) {
  if (samples.empty()) return std::nullopt;
  const auto [i, w] = bracket(samples, t);
  if (i == 0 || w >= 1.0) return samples[i].pose;
  const sim::Pose& a = samples[i - 1].pose;
  const sim::Pose& b = samples[i].pose;
  return sim::Pose{mix(a.position, b.position, w), nlerp(a.rotation, b.rotation, w)};
}

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

}  // namespace

ReplayModel::ReplayModel(QObject* parent) : QObject(parent) {
  // About the display rate; the step is measured, so a late tick only makes a bigger step.
  timer_.setInterval(16);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &ReplayModel::advance);
}

ReplayModel::~ReplayModel() = default;

void ReplayModel::setRecording(recording::Recording rec, std::shared_ptr<const Dataset> anatomy) {
  if (!anatomy || !anatomy->image) throw std::runtime_error("no anatomy to replay the recording on");
  ReplayCarver carver(rec, anatomy->geometry());  // throws before anything changes

  auto dataset = std::make_shared<Dataset>(*anatomy);
  // Its own segment table over the same label voxels: colour or visibility edits of the replay
  // do not leak into the anatomy when that is open too. Labels are never written by the replay.
  if (anatomy->segmentation) {
    auto seg = std::make_shared<Segmentation>(anatomy->segmentation->geometry(), 0);
    for (int l = 0; l < anatomy->segmentation->layerCount(); ++l) seg->addLayer(anatomy->segmentation->layerPtr(l));
    seg->segments() = anatomy->segmentation->segments();
    dataset->segmentation = seg;
  }
  auto occupancy = std::make_shared<Volume>(anatomy->geometry(), ScalarType::UInt8);
  std::memset(occupancy->bytes().data(), 255, occupancy->bytes().size());
  dataset->occupancy = occupancy;
  dataset->name = anatomy->name + " (replay " + rec.meta.sessionId + ")";

  pause();
  writer_ = nullptr;
  recording_ = std::move(rec);
  carver_ = std::move(carver);
  dataset_ = dataset;
  occupancy_ = occupancy;
  duration_ = std::max(0.0, recording_.endTime());
  time_ = 0.0;
  // Writes at time 0 exactly (the first tick's removals) are part of "time 0".
  carver_.seekTime(0.0, occupancy_->data<uint8_t>());
  emit recordingChanged();
  emit timeChanged(time_);
}

void ReplayModel::load(const std::string& path, const std::string& sessionId, const std::string& anatomyPath) {
  recording::Recording rec = recording::readRecording(path, sessionId);
  std::shared_ptr<Dataset> anatomy;
  try {
    anatomy = recording::loadRecordedAnatomy(rec, anatomyPath);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  try {
    setRecording(std::move(rec), anatomy);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

void ReplayModel::clear() {
  pause();
  writer_ = nullptr;
  recording_ = {};
  carver_ = {};
  dataset_.reset();
  occupancy_.reset();
  duration_ = time_ = 0.0;
  emit recordingChanged();
  emit timeChanged(time_);
}

void ReplayModel::setTime(double t) {
  if (!dataset_) return;
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, duration_);
  if (t == time_) return;
  time_ = t;
  VoxelBox box;
  auto carve = [&](Volume& occupancy) {
    box = carver_.seekTime(t, occupancy.data<uint8_t>());
    return box;
  };
  // A drilling session started on the replay replaced the data set's occupancy: the replay then
  // carves only its own volume, which nobody shows.
  const bool shown = dataset_->occupancy == occupancy_;
  if (shown && writer_)
    writer_(carve);
  else
    carve(*occupancy_);
  if (!box.empty() && shown) emit voxelsChanged(box);
  emit timeChanged(time_);
}

void ReplayModel::play() {
  if (!dataset_ || playing()) return;
  if (time_ >= duration_) setTime(0.0);
  clock_.start();
  timer_.start();
  emit playingChanged(true);
}

void ReplayModel::pause() {
  if (!playing()) return;
  timer_.stop();
  emit playingChanged(false);
}

void ReplayModel::setPlaying(bool playing) { playing ? play() : pause(); }

void ReplayModel::setSpeed(double speed) {
  speed = std::clamp(std::isfinite(speed) ? speed : 1.0, kMinSpeed, kMaxSpeed);
  if (speed == speed_) return;
  speed_ = speed;
  emit speedChanged(speed_);
}

void ReplayModel::advance() {
  // Real elapsed time, not the timer's interval: a busy GUI thread slows the frame rate, never
  // the replay.
  const double elapsed = double(clock_.nsecsElapsed()) * 1e-9;
  clock_.start();
  setTime(time_ + elapsed * speed_);
  if (time_ >= duration_) pause();
}

std::optional<sim::Pose> ReplayModel::burrPoseAt(double t) const { return poseAt(recording_.burrPoses, t); }

std::optional<sim::Pose> ReplayModel::drillPoseAt(double t) const { return poseAt(recording_.drillPoses, t); }

sim::Burr ReplayModel::burrAt(double t) const {
  const auto& changes = recording_.burrChanges;
  if (changes.empty()) return {};
  const auto it = std::upper_bound(changes.begin(), changes.end(), t,
                                   [](double v, const recording::BurrSample& b) { return v < b.time; });
  // Before the first row the first burr was already mounted (every file starts with one).
  return it == changes.begin() ? changes.front().burr : std::prev(it)->burr;
}

Vec3 ReplayModel::forceAt(double t) const {
  const auto& w = recording_.wrenches;
  if (w.empty()) return {0, 0, 0};
  const auto [i, weight] = bracket(w, t);
  return i == 0 || weight >= 1.0 ? w[i].force : mix(w[i - 1].force, w[i].force, weight);
}

std::size_t ReplayModel::eventCountAt(double t) const {
  const auto& e = recording_.events;
  return static_cast<std::size_t>(
      std::upper_bound(e.begin(), e.end(), t, [](double v, const recording::RecordedEvent& a) { return v < a.time; }) -
      e.begin());
}

bool ReplayModel::drillOnAt(double t) const {
  bool on = false;
  const std::size_t n = eventCountAt(t);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& kind = recording_.events[i].kind;
    if (kind == "drill_on") on = true;
    // A lost command device stops the drill too (DrillSession does it before any drill_off).
    else if (kind == "drill_off" || kind == "device_disconnected") on = false;
  }
  return on;
}

std::vector<std::string> ReplayModel::warningsAt(double t) const {
  std::set<std::string> inside;
  const std::size_t n = eventCountAt(t);
  for (std::size_t i = 0; i < n; ++i) {
    const recording::RecordedEvent& e = recording_.events[i];
    if (e.kind == "warning_enter") inside.insert(e.value);
    else if (e.kind == "warning_leave") inside.erase(e.value);
  }
  return {inside.begin(), inside.end()};
}

std::vector<QPointF> ReplayModel::forceMagnitudeSeries(int maxPoints) const {
  const auto& w = recording_.wrenches;
  std::vector<QPointF> out;
  if (w.empty()) return out;
  const std::size_t buckets = std::max<std::size_t>(1, std::size_t(std::max(maxPoints, 1)));
  const std::size_t step = (w.size() + buckets - 1) / buckets;
  out.reserve(w.size() / step + 1);
  for (std::size_t b = 0; b < w.size(); b += step) {
    std::size_t peak = b;
    double peakN = norm(w[b].force);
    for (std::size_t i = b + 1; i < std::min(w.size(), b + step); ++i) {
      const double n = norm(w[i].force);
      if (n > peakN) { peakN = n; peak = i; }
    }
    out.emplace_back(w[peak].time, peakN);
  }
  return out;
}

}  // namespace fivrs
