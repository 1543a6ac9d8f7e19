#include "EditHistory.h"

#include <stdexcept>

namespace fivrs::editor {

std::size_t EditStep::bytes() const {
  std::size_t n = sizeof(EditStep) + label.size();
  for (const auto& p : patches) n += p.bytes() + sizeof(LayerPatch);
  if (tableChanged) n += (tableBefore.segments.size() + tableAfter.segments.size()) * sizeof(Segment);
  return n;
}

void restoreTable(Segmentation& segmentation, const TableState& state) {
  while (segmentation.layerCount() < state.layerCount) segmentation.addLayer();
  if (segmentation.layerCount() > state.layerCount) {
    // Segmentation has no removeLayer: rebuild it around the same layer buffers, in place.
    Segmentation fewer(segmentation.geometry(), 0);
    for (int l = 0; l < state.layerCount; ++l) fewer.addLayer(segmentation.layerPtr(l));
    segmentation = std::move(fewer);
  }
  segmentation.segments() = state.segments;
}

void EditHistory::push(EditStep step) {
  if (step.empty()) return;
  for (std::size_t i = next_; i < steps_.size(); ++i) bytes_ -= steps_[i].bytes();
  steps_.resize(next_);
  const std::size_t size = step.bytes();
  if (size > budget_) {
    clear();
    return;
  }
  std::size_t drop = 0;
  while (bytes_ + size > budget_ && drop < steps_.size()) bytes_ -= steps_[drop++].bytes();
  steps_.erase(steps_.begin(), steps_.begin() + static_cast<std::ptrdiff_t>(drop));
  steps_.push_back(std::move(step));
  bytes_ += size;
  next_ = steps_.size();
}

bool EditHistory::undo(Segmentation& segmentation) {
  if (!canUndo()) return false;
  const EditStep& s = steps_[--next_];
  // Patches first, while the layers they name still exist; then the table (which may drop a layer
  // the step added, empty again by now).
  for (auto p = s.patches.rbegin(); p != s.patches.rend(); ++p) applyPatch(segmentation, *p, false);
  if (s.tableChanged) restoreTable(segmentation, s.tableBefore);
  return true;
}

bool EditHistory::redo(Segmentation& segmentation) {
  if (!canRedo()) return false;
  const EditStep& s = steps_[next_++];
  // Layers the step added must exist before its patches land on them; the table comes last so a
  // removed segment's voxels are cleared before it leaves the table.
  if (s.tableChanged)
    while (segmentation.layerCount() < s.tableAfter.layerCount) segmentation.addLayer();
  for (const auto& p : s.patches) applyPatch(segmentation, p, true);
  if (s.tableChanged) restoreTable(segmentation, s.tableAfter);
  return true;
}

void EditHistory::clear() {
  steps_.clear();
  next_ = 0;
  bytes_ = 0;
}

}  // namespace fivrs::editor
