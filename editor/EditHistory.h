#pragma once
// Undo and redo for the segment editor: each step keeps only the layer boxes it changed (before
// and after) and, for segment operations, the segment table and layer count around it. The
// history has a byte budget: the oldest steps go first, and a step larger than the whole budget
// cannot be undone (the history before it is dropped too, since undoing those without it would
// restore voxels into the wrong state).
#include <cstddef>
#include <string>
#include <vector>

#include "SegmentMasks.h"
#include "core/Segmentation.h"

namespace fivrs::editor {

struct TableState {
  std::vector<Segment> segments;
  int layerCount = 0;
};

struct EditStep {
  std::string label;                // "margin 1 mm on bone", shown as "Undo <label>"
  std::vector<LayerPatch> patches;  // in the order they were made
  bool tableChanged = false;
  TableState tableBefore, tableAfter;
  std::size_t bytes() const;
  bool empty() const { return patches.empty() && !tableChanged; }
};

// Brings a segmentation to `state`'s layer count (new layers are zero; removed ones must be) and
// segment table. The Segmentation object stays the same (metadata attached to it stays).
void restoreTable(Segmentation& segmentation, const TableState& state);

class EditHistory {
 public:
  static constexpr std::size_t kDefaultBudget = std::size_t(512) << 20;
  explicit EditHistory(std::size_t byteBudget = kDefaultBudget) : budget_(byteBudget) {}

  // Records a step that has been applied; clears the redo steps.
  void push(EditStep step);
  bool canUndo() const { return next_ > 0; }
  bool canRedo() const { return next_ < steps_.size(); }
  std::string undoLabel() const { return canUndo() ? steps_[next_ - 1].label : std::string(); }
  std::string redoLabel() const { return canRedo() ? steps_[next_].label : std::string(); }
  // Reverts / re-applies one step on `segmentation`; false when there is none.
  bool undo(Segmentation& segmentation);
  bool redo(Segmentation& segmentation);

  std::size_t size() const { return steps_.size(); }
  std::size_t bytes() const { return bytes_; }
  std::size_t budget() const { return budget_; }
  void clear();

 private:
  std::vector<EditStep> steps_;
  std::size_t next_ = 0;  // steps_[0, next_) can be undone, steps_[next_, end) redone
  std::size_t bytes_ = 0;
  std::size_t budget_;
};

}  // namespace fivrs::editor
