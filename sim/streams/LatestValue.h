#pragma once
// The newest value from one writer thread for one reader thread, without locks or tearing
// (a triple buffer): the writer never waits for the reader, the reader always gets a whole
// value, the most recent one written. Used for device input -> haptic thread.
#include <atomic>
#include <cstdint>

namespace fivrs::sim {

template <typename T> class LatestValue {
 public:
  LatestValue() = default;
  explicit LatestValue(const T& initial) {
    for (T& s : slots_) s = initial;
  }

  // Writer side.
  void write(const T& value) {
    slots_[back_] = value;
    const uint8_t previous = middle_.exchange(static_cast<uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = previous & kIndex;
  }

  // Reader side: the newest value; `fresh` (optional) says whether it is new since the last read.
  const T& read(bool* fresh = nullptr) {
    const bool isNew = (middle_.load(std::memory_order_relaxed) & kFresh) != 0;
    if (isNew) {
      const uint8_t previous = middle_.exchange(front_, std::memory_order_acq_rel);
      front_ = previous & kIndex;
    }
    if (fresh) *fresh = isNew;
    return slots_[front_];
  }

 private:
  static constexpr uint8_t kFresh = 0x4;
  static constexpr uint8_t kIndex = 0x3;
  T slots_[3]{};
  uint8_t back_ = 0;                // writer's slot
  std::atomic<uint8_t> middle_{1};  // the hand-over slot, with the fresh bit
  uint8_t front_ = 2;               // reader's slot
};

}  // namespace fivrs::sim
