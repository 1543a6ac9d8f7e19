#pragma once
// One recorded session being replayed, without widgets (tests drive it headless): the recording,
// a copy of its anatomy whose occupancy is carved to the current time, the play/pause state and
// speed, and what happened at a time (drill pose, burr, force, warnings, events). The Recordings
// dock shows it; Document and View3DWidget are the dock's business: once the dock adds dataset()
// to the Document, it hands the model a writer and every carving step goes through the Document.
#include <QElapsedTimer>
#include <QObject>
#include <QPointF>
#include <QTimer>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ReplayCarver.h"
#include "core/Dataset.h"
#include "io/recording/Recording.h"

namespace fivrs {

class ReplayModel : public QObject {
  Q_OBJECT
 public:
  static constexpr double kMinSpeed = 0.25;
  static constexpr double kMaxSpeed = 8.0;

  explicit ReplayModel(QObject* parent = nullptr);
  ~ReplayModel() override;

  // Replays `recording` on `anatomy`, the data set it was made on (loadRecordedAnatomy finds it).
  // The anatomy is not modified: dataset() shares its voxels and has its own occupancy and segment
  // table. Time goes to 0, paused. Throws std::runtime_error when the grids differ (nothing changes).
  void setRecording(recording::Recording recording, std::shared_ptr<const Dataset> anatomy);
  // readRecording(path, sessionId) and loadRecordedAnatomy(rec, anatomyPath), then setRecording.
  // Throws std::runtime_error naming the path and what is wrong.
  void load(const std::string& path, const std::string& sessionId = {}, const std::string& anatomyPath = {});
  void clear();

  // Runs a carving step on dataset()'s occupancy (Document::editOccupancy, which tells the views);
  // the edit returns the box it wrote. Without one (headless, before the dock adds the data set)
  // the model writes the occupancy itself. setRecording and clear drop it: it is per data set.
  using OccupancyWriter = std::function<void(const std::function<VoxelBox(Volume&)>& edit)>;
  void setOccupancyWriter(OccupancyWriter writer) { writer_ = std::move(writer); }

  bool hasRecording() const { return dataset_ != nullptr; }
  const recording::Recording& recording() const { return recording_; }
  // The replayed anatomy, named "<anatomy> (replay <session>)"; null without a recording.
  std::shared_ptr<Dataset> dataset() const { return dataset_; }

  double duration() const { return duration_; }
  double time() const { return time_; }
  bool playing() const { return timer_.isActive(); }
  double speed() const { return speed_; }
  // Voxels removed at time() and the writes in the whole recording (info line, tests).
  std::size_t removedVoxels() const { return carver_.removedNow(); }
  std::size_t carvingSteps() const { return carver_.size(); }

  // What the recording says at time t. Poses are interpolated between the two ticks around t
  // (clamped to the first and last); nullopt when the recording has none.
  std::optional<sim::Pose> burrPoseAt(double t) const;   // the proxy: what the live view draws
  std::optional<sim::Pose> drillPoseAt(double t) const;  // the device's (goal) pose
  sim::Burr burrAt(double t) const;                      // the burr mounted then
  Vec3 forceAt(double t) const;                          // N, interpolated like the poses
  bool drillOnAt(double t) const;                        // after drill_on, before drill_off
  // Names of the segments inside the warning margin at t (warning_enter without its leave yet).
  std::vector<std::string> warningsAt(double t) const;
  // Events with time <= t: a prefix of recording().events.
  std::size_t eventCountAt(double t) const;
  // |force| over the session in at most about maxPoints points; each is the largest of its span,
  // so short peaks stay visible in a small plot.
  std::vector<QPointF> forceMagnitudeSeries(int maxPoints = 1500) const;

 public slots:
  // Clamped to [0, duration()]. Carves or un-carves only the voxels changed in between.
  void setTime(double t);
  // At the end, play starts again from 0. Playback stops by itself at the end.
  void play();
  void pause();
  void setPlaying(bool playing);
  void togglePlaying() { setPlaying(!playing()); }
  // Clamped to [kMinSpeed, kMaxSpeed].
  void setSpeed(double speed);

 signals:
  void recordingChanged();  // setRecording or clear
  void timeChanged(double t);
  // Occupancy of dataset() changed inside box (emitted before the timeChanged of that move).
  void voxelsChanged(const fivrs::VoxelBox& box);
  void playingChanged(bool playing);
  void speedChanged(double speed);

 private:
  void advance();

  recording::Recording recording_;
  std::shared_ptr<Dataset> dataset_;
  // The volume the carver writes: dataset_'s occupancy unless someone replaced that (a drilling
  // session started on the replay), which the replay then leaves alone.
  std::shared_ptr<Volume> occupancy_;
  OccupancyWriter writer_;
  ReplayCarver carver_;
  double duration_ = 0.0;
  double time_ = 0.0;
  double speed_ = 1.0;
  QTimer timer_;
  QElapsedTimer clock_;  // real time since the last playback step
};

}  // namespace fivrs
