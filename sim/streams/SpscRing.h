#pragma once
// A bounded single-producer / single-consumer ring, lock-free and allocation-free after
// construction: the haptic thread pushes, one consumer thread pops. Capacity is rounded up to a
// power of two. push() fails (never blocks) when full; the producer decides what to do.
#include <atomic>
#include <cstddef>
#include <memory>
#include <new>

namespace fivrs::sim {

template <typename T> class SpscRing {
 public:
  explicit SpscRing(std::size_t capacity) {
    std::size_t c = 2;
    while (c < capacity) c <<= 1;
    mask_ = c - 1;
    slots_ = std::make_unique<T[]>(c);
  }
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  std::size_t capacity() const { return mask_ + 1; }

  bool push(const T& value) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tailCache_ > mask_) {
      tailCache_ = tail_.load(std::memory_order_acquire);
      if (head - tailCache_ > mask_) return false;
    }
    slots_[head & mask_] = value;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  bool pop(T& out) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == headCache_) {
      headCache_ = head_.load(std::memory_order_acquire);
      if (tail == headCache_) return false;
    }
    out = slots_[tail & mask_];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Pops up to `max` values into `out`; returns how many.
  std::size_t popMany(T* out, std::size_t max) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    headCache_ = head_.load(std::memory_order_acquire);
    std::size_t n = headCache_ - tail;
    if (n > max) n = max;
    for (std::size_t q = 0; q < n; ++q) out[q] = slots_[(tail + q) & mask_];
    tail_.store(tail + n, std::memory_order_release);
    return n;
  }

  // Approximate from either side; exact when the other side is idle.
  std::size_t size() const {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }
  bool empty() const { return size() == 0; }

 private:
  // Producer and consumer indices on separate cache lines so they do not false-share.
  alignas(64) std::atomic<std::size_t> head_{0};
  std::size_t tailCache_ = 0;  // producer's last view of tail_
  alignas(64) std::atomic<std::size_t> tail_{0};
  std::size_t headCache_ = 0;  // consumer's last view of head_
  alignas(64) std::size_t mask_ = 0;
  std::unique_ptr<T[]> slots_;
};

}  // namespace fivrs::sim
