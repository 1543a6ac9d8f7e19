#include "StrokeHistory.h"

namespace fivrs::sim {

StrokeHistory::StrokeHistory(std::size_t voxelCount, int maxStrokes)
    : touched_((voxelCount + 63) / 64, 0), maxStrokes_(maxStrokes < 1 ? 1 : maxStrokes) {}

void StrokeHistory::beginStroke() {
  if (open_) return;
  open_ = true;
  strokes_.emplace_back();
  strokes_.back().reserve(1 << 16);
  while (int(strokes_.size()) > maxStrokes_) strokes_.pop_front();
}

void StrokeHistory::endStroke() {
  if (!open_) return;
  open_ = false;
  clearMarks(strokes_.back());
  if (strokes_.back().empty()) strokes_.pop_back();
}

void StrokeHistory::recordChange(std::size_t voxel, uint8_t before) {
  if (!open_) return;
  uint64_t& word = touched_[voxel >> 6];
  const uint64_t bit = uint64_t(1) << (voxel & 63);
  if (word & bit) return;
  word |= bit;
  strokes_.back().push_back({uint32_t(voxel), before});
}

std::vector<StrokeHistory::Entry> StrokeHistory::popStroke() {
  endStroke();
  if (strokes_.empty()) return {};
  std::vector<Entry> entries = std::move(strokes_.back());
  strokes_.pop_back();
  return entries;
}

void StrokeHistory::clear() {
  if (open_) clearMarks(strokes_.back());
  strokes_.clear();
  open_ = false;
}

void StrokeHistory::clearMarks(const std::vector<Entry>& entries) {
  for (const Entry& e : entries) touched_[e.first >> 6] &= ~(uint64_t(1) << (e.first & 63));
}

}  // namespace fivrs::sim
