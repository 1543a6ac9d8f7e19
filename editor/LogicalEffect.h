#pragma once
// Logical operators with another segment, as Slicer's Logical operators effect:
//   copy       the segment becomes the other one
//   add        union
//   subtract   the other one's voxels are removed
//   intersect  only voxels in both stay
#include <string>

#include "Effect.h"

namespace fivrs::editor {

enum class LogicalOperation { Copy, Add, Subtract, Intersect };

class LogicalEffect : public Effect {
 public:
  // `other` names the second segment (SegmentEditor looks it up by name, then by id).
  LogicalEffect(LogicalOperation operation, std::string other);
  std::string describe() const override;
  std::string otherSegmentName() const override { return other_; }
  EffectResult apply(const EffectInput& input, const Progress& progress) const override;

 private:
  LogicalOperation operation_;
  std::string other_;
};

}  // namespace fivrs::editor
