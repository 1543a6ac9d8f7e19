#pragma once
// What the publisher holds back for a consumer whose ring is full, in order, on the haptic thread
// alone. Its room is allocated when the consumer subscribes, so holding back allocates nothing;
// only a consumer further behind than that room makes it grow (an allocation, counted in
// growths(), rather than a lost voxel).
#include <cstddef>
#include <vector>

namespace fivrs::sim {

template <typename T> class HoldBackQueue {
 public:
  explicit HoldBackQueue(std::size_t capacity = 0) : slots_(capacity < 1 ? 1 : capacity) {}

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return slots_.size(); }
  std::size_t growths() const { return growths_; }
  const T& front() const { return slots_[first_]; }
  void popFront() {
    first_ = (first_ + 1) % slots_.size();
    --size_;
  }
  void pushBack(const T& v) {
    if (size_ == slots_.size()) grow();
    slots_[(first_ + size_) % slots_.size()] = v;
    ++size_;
  }

 private:
  void grow() {
    std::vector<T> bigger(slots_.size() * 2);
    for (std::size_t n = 0; n < size_; ++n) bigger[n] = slots_[(first_ + n) % slots_.size()];
    slots_.swap(bigger);
    first_ = 0;
    ++growths_;
  }

  std::vector<T> slots_;
  std::size_t first_ = 0;
  std::size_t size_ = 0;
  std::size_t growths_ = 0;
};

}  // namespace fivrs::sim
