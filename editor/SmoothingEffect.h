#pragma once
// Smoothing with a kernel size in mm, as 3D Slicer's Smoothing effect defines it: the size is the
// kernel's diameter, turned per axis into an odd number of voxels round((mm / spacing + 1) / 2) * 2 - 1
// (an even kernel would shift the segment), so a 3 mm kernel on 1 mm voxels is 3 voxels wide
// and one smaller than a voxel does nothing. The kernel is an ellipsoid of that size.
//   median   ITK's BinaryMedianImageFilter: removes protrusions and fills holes smaller than it
//   opening  ITK's BinaryMorphologicalOpeningImageFilter: removes extrusions smaller than it
//   closing  ITK's BinaryMorphologicalClosingImageFilter (safe border): fills gaps smaller than it
#include "Effect.h"

namespace fivrs::editor {

enum class SmoothingMethod { Median, Opening, Closing };

class SmoothingEffect : public Effect {
 public:
  // std::invalid_argument for a kernel size that is not > 0.
  SmoothingEffect(SmoothingMethod method, double kernelMm);
  std::string describe() const override;
  EffectResult apply(const EffectInput& input, const Progress& progress) const override;

 private:
  SmoothingMethod method_;
  double kernelMm_;
};

// The kernel radius in voxels per axis for a kernel size in mm (Slicer's rounding, see above).
Index3 smoothingRadius(const ImageGeometry& g, double kernelMm);

}  // namespace fivrs::editor
