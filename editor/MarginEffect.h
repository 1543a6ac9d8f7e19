#pragma once
// Margin: grows (mm > 0) or shrinks (mm < 0) the segment by a distance in mm, through ITK's
// SignedMaurerDistanceMapImageFilter with the grid's spacing, so the margin is round in mm on
// anisotropic grids (a morphological kernel of whole voxels would not be):
//   grow   a voxel joins when its centre is within mm of a segment voxel's centre
//   shrink a voxel stays when its centre is more than |mm| from every non-segment voxel's centre
// Outside the grid counts as unknown, not as background: a segment touching the border is not
// eaten from that side (as Slicer's margin, whose kernel only reads voxels inside the image).
#include "Effect.h"

namespace fivrs::editor {

class MarginEffect : public Effect {
 public:
  // std::invalid_argument for 0 or a non-finite distance.
  explicit MarginEffect(double mm);
  std::string describe() const override;
  EffectResult apply(const EffectInput& input, const Progress& progress) const override;

 private:
  double mm_;
};

// Voxels of `mask` within mm of a set voxel (the grown mask), computed in the set voxels' box
// padded by the distance; shared with the smoothing effects. Progress as in Effect::apply.
BinaryMask growByDistance(const BinaryMask& mask, double mm, const Progress& progress);

}  // namespace fivrs::editor
