#pragma once
// An effect computes a segment's new mask from its current one (and, for some, from the image or
// another segment). It changes nothing itself: SegmentEditor commits the result with the masking
// rules and records it for undo, so every effect is undoable by construction and a cancelled one
// leaves no trace. Effects are immutable once built and may run on a worker thread.
#include <string>
#include <vector>

#include "BinaryMask.h"
#include "Progress.h"
#include "core/Volume.h"

namespace fivrs::editor {

struct EffectInput {
  const BinaryMask& segment;          // the edited segment as it is now
  const Volume* intensity = nullptr;  // the image the segmentation is drawn on (may be null)
  const BinaryMask* other = nullptr;  // the second segment of a logical operation
};

struct EffectResult {
  BinaryMask segment;                   // the edited segment's new mask
  std::vector<BinaryMask> newSegments;  // masks for segments the effect creates (split islands)
};

class Effect {
 public:
  virtual ~Effect() = default;
  // What the history and the command line call it: "margin 1 mm", "threshold 226..3071".
  virtual std::string describe() const = 0;
  virtual bool needsIntensity() const { return false; }
  // The name of a second segment the effect reads (logical operations), else empty.
  virtual std::string otherSegmentName() const { return {}; }
  // Throws EditCancelled when progress says so, std::invalid_argument on unusable input.
  virtual EffectResult apply(const EffectInput& input, const Progress& progress) const = 0;
};

}  // namespace fivrs::editor
