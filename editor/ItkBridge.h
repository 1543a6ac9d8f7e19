#pragma once
// Internal to editor/ (its users get no ITK include path): a box of a BinaryMask as an ITK image
// with the grid's spacing, so ITK's filters measure their radii and distances in mm, and the
// link from an ITK filter's progress events to our Progress (cancel aborts the filter).
//
// Direction and origin are left at identity/zero: the filters used here depend on spacing only,
// and the box's result is copied back by index.
#include <itkImage.h>
#include <itkProcessObject.h>

#include "BinaryMask.h"
#include "Progress.h"

namespace fivrs::editor::itkbridge {

using MaskImage = itk::Image<unsigned char, 3>;
using SliceImage = itk::Image<unsigned char, 2>;
using DistanceSlice = itk::Image<float, 2>;
using DistanceImage = itk::Image<float, 3>;

// The voxels of `box` as a new ITK image (1 inside, 0 outside; the other way round if invert).
MaskImage::Pointer toItk(const BinaryMask& mask, const VoxelBox& box, bool invert = false);
// Writes pred(value) of every voxel of an ITK image made by toItk(…, box) back into `mask`.
template <typename Image, typename Pred>
void fromItk(const Image* image, const VoxelBox& box, BinaryMask& mask, Pred pred) {
  const auto* p = image->GetBufferPointer();
  for (int k = box.lo[2]; k <= box.hi[2]; ++k)
    for (int j = box.lo[1]; j <= box.hi[1]; ++j)
      for (int i = box.lo[0]; i <= box.hi[0]; ++i) mask.set(i, j, k, pred(*p++));
}

// Runs filter->Update() with its progress forwarded to `progress`; a cancel aborts the filter
// and throws EditCancelled.
void runFilter(itk::ProcessObject* filter, const Progress& progress);

}  // namespace fivrs::editor::itkbridge
