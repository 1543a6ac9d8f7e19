#pragma once
// The state both stand-in libraries share in kind: the trajectory, the frame counter, stepped
// frames, injected errors and the recorded forces, behind one mutex (the back-end's servo thread
// and the test thread both touch it). Header-only, compiled into each stand-in.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <vector>

#include "StandInControl.h"

namespace fivrs::standin {

class StandInDevice {
 public:
  void reset() {
    std::lock_guard<std::mutex> lock(mutex_);
    trajectory_.clear();
    frame_ = 0;
    served_ = 0;
    asksAfter_ = -1;
    stepped_ = false;
    granted_ = 0;
    errorCode_ = 0;
    errorFrame_ = -2;
    delivered_ = false;
    openError_ = 0;
    forces_.clear();
    cv_.notify_all();
  }
  void setTrajectory(const FivrsStandInSample* samples, int count) {
    std::lock_guard<std::mutex> lock(mutex_);
    trajectory_.assign(samples, samples + (count > 0 ? count : 0));
  }
  void setStepped(bool on) {
    std::lock_guard<std::mutex> lock(mutex_);
    stepped_ = on;
    granted_ = 0;
    cv_.notify_all();
  }
  // Test thread: grant frames, then wait until they ran and the back-end asked for the next one
  // (so whatever it did with the last granted frame is finished).
  bool step(int frames) {
    std::unique_lock<std::mutex> lock(mutex_);
    const long long target = frame_ + frames;
    granted_ += frames;
    cv_.notify_all();
    const bool ok = cv_.wait_for(lock, std::chrono::seconds(5), [&] { return frame_ >= target && (asksAfter_ >= target || delivered_); });
    return ok;
  }
  // Servo side: may a frame run now? Stepped: waits up to `waitMs` for a grant.
  bool beginFrame(int waitMs) {
    std::unique_lock<std::mutex> lock(mutex_);
    asksAfter_ = frame_;
    cv_.notify_all();
    if (!stepped_) {
      served_ = frame_;
      return true;
    }
    if (!cv_.wait_for(lock, std::chrono::milliseconds(waitMs), [&] { return !stepped_ || granted_ > 0; })) return false;
    if (stepped_) --granted_;
    served_ = frame_;
    return true;
  }
  void endFrame() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++frame_;
    cv_.notify_all();
  }
  FivrsStandInSample sample() const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (trajectory_.empty()) return FivrsStandInSample{{0, 0, 0}, {1, 0, 0, 0, 1, 0, 0, 0, 1}, 0};
    // The frame being served (between two frames, the last one): what the device last measured.
    const std::size_t i = static_cast<std::size_t>(served_) < trajectory_.size() ? std::size_t(served_) : trajectory_.size() - 1;
    return trajectory_[i];
  }
  // The error due at the current frame, once.
  int takeError() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (errorCode_ == 0) return 0;
    if (errorFrame_ == -1 || frame_ >= errorFrame_) {
      const int code = errorCode_;
      errorCode_ = 0;
      delivered_ = true;  // the back-end stops asking for frames after an error
      return code;
    }
    return 0;
  }
  void injectError(int code, long long atFrame) {
    std::lock_guard<std::mutex> lock(mutex_);
    errorCode_ = code;
    errorFrame_ = atFrame < 0 ? -1 : atFrame;
  }
  void setOpenError(int code) {
    std::lock_guard<std::mutex> lock(mutex_);
    openError_ = code;
  }
  int openError() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return openError_;
  }
  void recordForce(const double f[3]) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (forces_.size() < 3 * 2000000) forces_.insert(forces_.end(), f, f + 3);
  }
  long long frames() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return frame_;
  }
  int forces(double* xyz, int max) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const int n = static_cast<int>(forces_.size() / 3);
    for (int i = 0; i < n && i < max; ++i)
      for (int a = 0; a < 3; ++a) xyz[3 * i + a] = forces_[std::size_t(3 * i + a)];
    return n;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<FivrsStandInSample> trajectory_;
  long long frame_ = 0;   // frames completed
  long long served_ = 0;  // the frame whose sample the device reports
  long long asksAfter_ = -1;
  bool stepped_ = false;
  long long granted_ = 0;
  int errorCode_ = 0;
  long long errorFrame_ = -2;
  bool delivered_ = false;
  int openError_ = 0;
  std::vector<double> forces_;
};

}  // namespace fivrs::standin
