#pragma once
// A small bounded queue of gaze and pupil samples between threads: the eye tracker's network
// thread fills one, the session drains it; the recorder's gazeInput() is another that the
// session fills and the recorder thread drains. Eye data arrive at a few hundred samples per
// second and never on the haptic thread, so a mutex is fine (and any number of producers may
// push). When full, new samples are dropped and counted: a stalled consumer never makes the
// producer wait or grow without bound.
#include <cstddef>
#include <cstdint>
#include <mutex>

#include "GazeSample.h"

namespace fivrs::sim {

class GazeQueue {
 public:
  // At most `capacity` gaze and `capacity` pupil samples waiting (about 80 s at 200 Hz, two eyes).
  explicit GazeQueue(std::size_t capacity = 1u << 15) : capacity_(capacity) {}
  GazeQueue(const GazeQueue&) = delete;
  GazeQueue& operator=(const GazeQueue&) = delete;

  bool push(const GazeSample& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (items_.gaze.size() >= capacity_) {
      ++dropped_;
      return false;
    }
    items_.gaze.push_back(s);
    ++pushed_;
    return true;
  }
  bool push(const PupilSample& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (items_.pupil.size() >= capacity_) {
      ++dropped_;
      return false;
    }
    items_.pupil.push_back(s);
    ++pushed_;
    return true;
  }
  // Pushes all of `batch` (what fits).
  void push(const GazeBatch& batch) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const GazeSample& s : batch.gaze) {
      if (items_.gaze.size() >= capacity_) ++dropped_;
      else items_.gaze.push_back(s), ++pushed_;
    }
    for (const PupilSample& s : batch.pupil) {
      if (items_.pupil.size() >= capacity_) ++dropped_;
      else items_.pupil.push_back(s), ++pushed_;
    }
  }
  // Appends everything waiting to `out` (oldest first) and empties the queue.
  void takeInto(GazeBatch& out) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (out.empty()) {
      std::swap(out, items_);  // the common case: no copy
      items_.clear();
      return;
    }
    out.gaze.insert(out.gaze.end(), items_.gaze.begin(), items_.gaze.end());
    out.pupil.insert(out.pupil.end(), items_.pupil.begin(), items_.pupil.end());
    items_.clear();
  }
  GazeBatch take() {
    GazeBatch b;
    takeInto(b);
    return b;
  }

  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return items_.gaze.size() + items_.pupil.size();
  }
  uint64_t pushed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return pushed_;
  }
  uint64_t dropped() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
  }

 private:
  mutable std::mutex mutex_;
  std::size_t capacity_;
  GazeBatch items_;
  uint64_t pushed_ = 0, dropped_ = 0;
};

}  // namespace fivrs::sim
