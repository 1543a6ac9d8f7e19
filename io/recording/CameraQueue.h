#pragma once
// Camera frames and the view camera's poses on their way to the recorder thread: the session
// renders frames on its GUI thread and pushes them with the camera's pose every displayed frame;
// the recorder takes them. Frames are megabytes, so their queue is short: when the disk or the
// recorder falls behind, new frames are dropped and counted rather than piling up (the haptic
// loop never sees any of this). Poses are small; a few seconds of them are kept.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>

#include "core/CameraFrame.h"
#include "sim/streams/Pose.h"

namespace fivrs::recording {

class CameraQueue {
 public:
  explicit CameraQueue(std::size_t capacity = 8) : capacity_(capacity) {}
  CameraQueue(const CameraQueue&) = delete;
  CameraQueue& operator=(const CameraQueue&) = delete;

  bool push(CameraFrame frame) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (frames_.size() >= capacity_) return void(++dropped_), false;
    frames_.push_back(std::move(frame));
    return true;
  }
  struct TimedPose {
    double time = 0.0;
    sim::Pose pose;
  };
  bool pushPose(double time, const sim::Pose& pose) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (poses_.size() >= kPoseCapacity) return void(++dropped_), false;
    poses_.push_back({time, pose});
    return true;
  }
  std::size_t takePosesInto(std::deque<TimedPose>& out) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t n = poses_.size();
    out.insert(out.end(), poses_.begin(), poses_.end());
    poses_.clear();
    return n;
  }
  // Moves every waiting frame to the back of `out`, oldest first.
  std::size_t takeInto(std::deque<CameraFrame>& out) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t n = frames_.size();
    for (CameraFrame& f : frames_) out.push_back(std::move(f));
    frames_.clear();
    return n;
  }
  std::uint64_t dropped() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
  }

 private:
  mutable std::mutex mutex_;
  static constexpr std::size_t kPoseCapacity = 1024;  // 10 s at 100 frames/s
  std::deque<CameraFrame> frames_;
  std::deque<TimedPose> poses_;
  std::size_t capacity_;
  std::uint64_t dropped_ = 0;
};

}  // namespace fivrs::recording
