#pragma once
// The segment editor's logic, as 3D Slicer's Segment Editor and ITK-SNAP split it: this holds the
// segmentation being edited, the image it is drawn on, the masking rule and the undo history;
// effects (Effect.h) compute new masks; a panel is a view that calls these and listens to nothing
// else. No Qt: fivrs-cli edit and the tests drive the same code.
//
// Effects run in two halves so a long one can run on a worker thread (EffectRunner):
//   prepare()  on the owner's thread: copies what the effect reads (the segment's mask, the
//              other segment's mask, a reference to the image)
//   run()      anywhere, any time: computes the result, touching nothing shared
//   commit()   on the owner's thread: writes the result with the masking rule, one undo step
// Everything that changes the segmentation happens on the owner's thread, so a cancelled or
// failed run leaves it untouched.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "Effect.h"
#include "EditHistory.h"
#include "SegmentMasks.h"
#include "core/Segmentation.h"
#include "core/Volume.h"

namespace fivrs::editor {

struct PreparedEdit {
  std::string segmentId;  // the edited segment, found again by id at commit
  std::string label;      // the undo step's label
  std::shared_ptr<const Effect> effect;
  BinaryMask segment;
  std::optional<BinaryMask> other;
  std::shared_ptr<const Volume> intensity;

  EffectResult run(const Progress& progress) const;
};

class SegmentEditor {
 public:
  // `intensity` may be null (then effects that need it refuse); it must be on the segmentation's
  // grid (std::invalid_argument otherwise). It is only read, also from worker threads.
  SegmentEditor(std::shared_ptr<Segmentation> segmentation, std::shared_ptr<const Volume> intensity,
                std::size_t historyBytes = EditHistory::kDefaultBudget);

  Segmentation& segmentation() { return *segmentation_; }
  const Segmentation& segmentation() const { return *segmentation_; }
  const std::shared_ptr<const Volume>& intensity() const { return intensity_; }

  OverwriteMode overwriteMode() const { return overwrite_; }
  void setOverwriteMode(OverwriteMode mode) { overwrite_ = mode; }

  // Index in segments() of the segment with this name, else with this id, else -1.
  int findSegment(const std::string& nameOrId) const;

  // Segment operations, one undo step each. addSegment returns the new segment's index: the next
  // free label on the first layer that has one (a new layer when all 255 are taken), a unique id
  // "Segment_N", the name given (or that id) and the colour given (or the next of a palette).
  int addSegment(const std::string& name = {}, std::optional<Color> color = std::nullopt);
  void removeSegment(int index);  // its voxels are cleared
  void renameSegment(int index, const std::string& name);
  void recolourSegment(int index, const Color& color);

  // std::invalid_argument when the segment, the other segment or a needed image is missing.
  PreparedEdit prepare(int segmentIndex, std::shared_ptr<const Effect> effect) const;
  // Writes a result computed from `edit`; new segments (split islands) are added after the edited
  // one as "<name> 2", "<name> 3"... Returns false when the edit changed nothing (no undo step).
  bool commit(const PreparedEdit& edit, const EffectResult& result);
  // prepare + run + commit on this thread.
  bool apply(int segmentIndex, std::shared_ptr<const Effect> effect, const Progress& progress = {});

  EditHistory& history() { return history_; }
  bool undo() { return history_.undo(*segmentation_); }
  bool redo() { return history_.redo(*segmentation_); }

 private:
  TableState table() const;
  int addSegmentTo(EditStep& step, const std::string& name, std::optional<Color> color);
  int indexOfId(const std::string& id) const;

  std::shared_ptr<Segmentation> segmentation_;
  std::shared_ptr<const Volume> intensity_;
  OverwriteMode overwrite_ = OverwriteMode::All;
  EditHistory history_;
};

}  // namespace fivrs::editor
