#pragma once
// Fill between slices: the user draws the segment on some slices, the effect fills the empty
// slices between each pair of drawn ones.
//
// 3D Slicer does this with ITK's MorphologicalContourInterpolator (ITKMorphologicalContour-
// Interpolation), a remote module that Debian's ITK 5.2 does not ship (no header, no CMake
// module). This is signed-distance interpolation instead (Herman, Zheng and Bucholtz, "Shape-based
// interpolation", IEEE CG&A 1992): each drawn slice's 2-D signed distance map in mm (ITK's
// SignedMaurerDistanceMapImageFilter, in-plane spacing) is blended linearly between the two
// drawn slices and a voxel is filled where the blend is inside. It reproduces a slice drawn twice
// exactly and moves a contour linearly between two different ones; unlike morphological
// interpolation it does not pair up separate islands, so two blobs that shift by more than their
// own size between drawn slices are interpolated as two shrinking and growing blobs.
//
// The slices are those of one index axis: the one given, or by default the axis along which the
// drawn slices leave the most empty slices between them (where the user drew every few slices).
#include "Effect.h"

namespace fivrs::editor {

class FillBetweenSlicesEffect : public Effect {
 public:
  // axis 0, 1 or 2 (i, j, k), or -1 for the axis found from the drawing (see above).
  explicit FillBetweenSlicesEffect(int axis = -1);
  std::string describe() const override;
  EffectResult apply(const EffectInput& input, const Progress& progress) const override;

 private:
  int axis_;
};

// The axis the default picks for this mask (-1 when no axis has an empty slice between drawn ones).
int fillAxisOf(const BinaryMask& mask);

}  // namespace fivrs::editor
