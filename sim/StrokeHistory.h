#pragma once
// What each stroke (drill on .. drill off) changed, so "undo stroke" can give it back: the
// occupancy each voxel had before the stroke first touched it. A bit per voxel marks the voxels
// already logged in the open stroke, so a voxel cut a hundred times is logged once.
//
// Everything is allocated at construction: the haptic thread records, begins, ends and undoes
// strokes without allocating. Entries live in one ring of a fixed capacity; when a new entry needs
// the room, the oldest strokes are forgotten (they can no longer be undone). A stroke that alone
// outgrows the ring stops being logged and cannot be undone (overflowedStrokes() counts them).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fivrs::sim {

class StrokeHistory {
 public:
  // entryCapacity: voxel entries kept over all strokes (clamped to 1..voxelCount).
  StrokeHistory(std::size_t voxelCount, int maxStrokes, std::size_t entryCapacity);

  void beginStroke();
  void endStroke();
  bool inStroke() const { return open_; }
  void recordChange(std::size_t voxel, uint8_t before);

  // Closes the open stroke, then calls visit(voxel, occupancyBefore) for each entry of the newest
  // stroke, newest first, and forgets it. False when there is no stroke to undo.
  template <typename Visit> bool popStroke(Visit&& visit);
  std::size_t strokeCount() const { return count_; }
  std::size_t entryCapacity() const { return voxels_.size(); }
  std::size_t overflowedStrokes() const { return overflowed_; }
  void clear();

 private:
  struct Stroke {
    uint64_t start = 0;  // absolute entry index (the ring slot is start % capacity)
    uint64_t size = 0;
  };
  Stroke& newest() { return strokes_[(first_ + count_ - 1) % strokes_.size()]; }
  void dropOldest();
  void clearMarks(const Stroke& s);

  std::vector<uint64_t> touched_;  // a bit per voxel: logged in the open stroke
  std::vector<uint32_t> voxels_;   // the entry ring: voxel index ...
  std::vector<uint8_t> before_;    // ... and its occupancy before the stroke
  std::vector<Stroke> strokes_;    // a ring of maxStrokes + 1 (the open one)
  std::size_t first_ = 0;          // oldest stroke's slot
  std::size_t count_ = 0;          // strokes held, the open one included
  uint64_t head_ = 0;              // absolute index of the next entry
  std::size_t maxStrokes_;
  std::size_t overflowed_ = 0;
  bool open_ = false;
  bool openOverflowed_ = false;
};

template <typename Visit> bool StrokeHistory::popStroke(Visit&& visit) {
  endStroke();
  if (count_ == 0) return false;
  const Stroke s = newest();
  const std::size_t capacity = voxels_.size();
  for (uint64_t n = s.size; n-- > 0;) {
    const std::size_t slot = std::size_t((s.start + n) % capacity);
    visit(std::size_t(voxels_[slot]), before_[slot]);
  }
  --count_;
  head_ = s.start;  // its room is free again
  return true;
}

}  // namespace fivrs::sim
