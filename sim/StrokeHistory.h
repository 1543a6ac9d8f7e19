#pragma once
// What each stroke (drill on .. drill off) changed, so "undo stroke" can give it back: the
// occupancy each voxel had before the stroke first touched it. A bit per voxel marks the voxels
// already logged in the open stroke, so a voxel cut a hundred times is logged once.
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

namespace fivrs::sim {

class StrokeHistory {
 public:
  using Entry = std::pair<uint32_t, uint8_t>;  // voxel, occupancy before the stroke

  StrokeHistory(std::size_t voxelCount, int maxStrokes);

  void beginStroke();
  void endStroke();
  bool inStroke() const { return open_; }
  void recordChange(std::size_t voxel, uint8_t before);

  // The newest stroke's entries (the open stroke is closed first); empty when there is none.
  std::vector<Entry> popStroke();
  std::size_t strokeCount() const { return strokes_.size(); }
  void clear();

 private:
  void clearMarks(const std::vector<Entry>& entries);
  std::vector<uint64_t> touched_;
  std::deque<std::vector<Entry>> strokes_;
  int maxStrokes_;
  bool open_ = false;
};

}  // namespace fivrs::sim
