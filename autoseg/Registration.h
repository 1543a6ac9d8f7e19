#pragma once
// Internal to autoseg/: one atlas image registered to the target with ITK's registration v4
// (ImageRegistrationMethodv4, Mattes mutual information, multi-resolution, multi-threaded):
// rigid (Euler 3-D), affine, then diffeomorphic demons (a dense displacement field). The atlas
// image is already put on the
// target by its axis orientation (AtlasFrame.h), so every stage starts at the identity.
#include <itkCompositeTransform.h>

#include <functional>

#include "ItkImages.h"

namespace fivrs::autoseg::itkimg {

using CompositeTransform = itk::CompositeTransform<double, 3>;

struct RegistrationPlan {
  bool affine = true;
  bool deformable = true;
  int rigidIterations = 100;
  int affineIterations = 100;
  // Demons iterations at 1/4, 1/2 and full registration resolution; the displacement field's
  // Gaussian regularisation and the largest update, in voxels of each level.
  int demonsIterations[3] = {40, 30, 15};
  double demonsSigmaVoxels = 1.5;
  double demonsMaxStepVoxels = 2.0;
  // Of the fixed voxels the rigid and affine metric samples (random): 0.1 of an 80^3 grid is
  // ~50k points, plenty for 6 or 12 parameters (0.25 cost 2.5 times as long for the same result).
  double samplingFraction = 0.1;
  std::function<void(const std::string&)> log;  // one line per finished stage, with its seconds
};

// target -> atlas point mapping (ITK's fixed-to-moving direction). Throws AutosegError when the
// images do not overlap enough for the metric (ITK's "too many samples map outside").
CompositeTransform::Pointer registerAtlas(FloatImage* target, FloatImage* atlas, const RegistrationPlan& plan,
                                          const std::string& atlasName);

// The atlas image seen through the transform on the target's grid (linear; outside is air).
FloatImage::Pointer warpIntensity(FloatImage* atlas, const CompositeTransform* transform, const FloatImage* target);
// The atlas labels on the target's grid (nearest neighbour; outside is 0).
LabelImage::Pointer warpLabels(LabelImage* labels, const CompositeTransform* transform, const itk::ImageBase<3>* target);

}  // namespace fivrs::autoseg::itkimg
