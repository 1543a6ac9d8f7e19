#pragma once
// Camera frames on their way to the recorder thread: the session renders them on its GUI thread
// and pushes; the recorder takes them. Frames are megabytes, so the queue is short: when the
// disk or the recorder falls behind, new frames are dropped and counted rather than piling up
// (the haptic loop never sees any of this).
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>

#include "core/CameraFrame.h"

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
  std::deque<CameraFrame> frames_;
  std::size_t capacity_;
  std::uint64_t dropped_ = 0;
};

}  // namespace fivrs::recording
