#pragma once
// Internal to autoseg/: an atlas image put on the target by an axis orientation. Rather than
// composing a flip into every transform (rigid transforms cannot mirror), the atlas image gets a
// new origin and direction: x' = M^T (x - c_atlas) + c_target. The voxels are shared, not copied;
// from then on the identity is the initial alignment and every stage is a proper transform.
#include <itkImage.h>
#include <itkPoint.h>

#include <vector>

#include "OrientationSearch.h"

namespace fivrs::autoseg::itkimg {

template <typename Image>
typename Image::Pointer reframed(Image* atlas, const AxisOrientation& o, const itk::Point<double, 3>& atlasCentre,
                                 const itk::Point<double, 3>& targetCentre) {
  typename Image::DirectionType mt;  // M^T
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) mt(r, c) = o.m[c * 3 + r];
  auto out = Image::New();
  out->SetRegions(atlas->GetLargestPossibleRegion());
  out->SetSpacing(atlas->GetSpacing());
  out->SetPixelContainer(atlas->GetPixelContainer());
  out->SetDirection(mt * atlas->GetDirection());
  typename Image::PointType origin;
  for (unsigned r = 0; r < 3; ++r) {
    double v = targetCentre[r];
    for (unsigned c = 0; c < 3; ++c) v += mt(r, c) * (atlas->GetOrigin()[c] - atlasCentre[c]);
    origin[r] = v;
  }
  out->SetOrigin(origin);
  return out;
}

// Every orientation of `atlas` (centre ca) on `target` (centre ct), scored, best first; both on
// coarse grids (OrientationSearch.h).
std::vector<OrientationScore> rankOrientations(itk::Image<float, 3>* target, itk::Image<float, 3>* atlas,
                                               const itk::Point<double, 3>& ct, const itk::Point<double, 3>& ca);

}  // namespace fivrs::autoseg::itkimg
