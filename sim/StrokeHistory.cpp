#include "StrokeHistory.h"

#include <algorithm>

namespace fivrs::sim {

StrokeHistory::StrokeHistory(std::size_t voxelCount, int maxStrokes, std::size_t entryCapacity)
    : touched_((voxelCount + 63) / 64, 0),
      voxels_(std::clamp<std::size_t>(entryCapacity, 1, std::max<std::size_t>(voxelCount, 1))),
      before_(voxels_.size()),
      strokes_(std::size_t(maxStrokes < 1 ? 1 : maxStrokes) + 1),
      maxStrokes_(strokes_.size() - 1) {}

void StrokeHistory::beginStroke() {
  if (open_) return;
  if (count_ == strokes_.size()) dropOldest();  // cannot happen while closed strokes are capped
  open_ = true;
  openOverflowed_ = false;
  ++count_;
  newest() = Stroke{head_, 0};
}

void StrokeHistory::endStroke() {
  if (!open_) return;
  open_ = false;
  const Stroke s = newest();
  clearMarks(s);
  if (s.size == 0 || openOverflowed_) {
    --count_;  // nothing to undo, or not all of it: forgotten
    head_ = s.start;
  }
  while (count_ > maxStrokes_) dropOldest();
}

void StrokeHistory::recordChange(std::size_t voxel, uint8_t before) {
  if (!open_ || openOverflowed_) return;
  uint64_t& word = touched_[voxel >> 6];
  const uint64_t bit = uint64_t(1) << (voxel & 63);
  if (word & bit) return;
  const std::size_t capacity = voxels_.size();
  // Room for one more entry: forget the oldest closed strokes while the ring is full.
  while (count_ > 1 && head_ - strokes_[first_].start >= capacity) dropOldest();
  if (head_ - newest().start >= capacity) {
    openOverflowed_ = true;  // this stroke alone fills the ring
    ++overflowed_;
    return;
  }
  word |= bit;
  const std::size_t slot = std::size_t(head_ % capacity);
  voxels_[slot] = uint32_t(voxel);
  before_[slot] = before;
  ++head_;
  ++newest().size;
}

void StrokeHistory::clear() {
  if (open_) clearMarks(newest());
  count_ = 0;
  first_ = 0;
  head_ = 0;
  open_ = false;
  openOverflowed_ = false;
}

void StrokeHistory::dropOldest() {
  first_ = (first_ + 1) % strokes_.size();
  --count_;
}

void StrokeHistory::clearMarks(const Stroke& s) {
  const std::size_t capacity = voxels_.size();
  for (uint64_t n = 0; n < s.size; ++n) {
    const uint32_t v = voxels_[std::size_t((s.start + n) % capacity)];
    touched_[v >> 6] &= ~(uint64_t(1) << (v & 63));
  }
}

}  // namespace fivrs::sim
