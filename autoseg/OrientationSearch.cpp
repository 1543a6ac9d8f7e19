#include "OrientationSearch.h"

#include <itkIdentityTransform.h>
#include <itkLinearInterpolateImageFunction.h>
#include <itkResampleImageFilter.h>

#include <algorithm>

#include "AtlasFrame.h"
#include "ItkImages.h"

namespace fivrs::autoseg {

using itkimg::FloatImage;

int AxisOrientation::determinant() const {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
}

std::string AxisOrientation::describe() const {
  std::string out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (m[r * 3 + c] != 0) {
        if (!out.empty()) out += ' ';
        out += m[r * 3 + c] > 0 ? '+' : '-';
        out += static_cast<char>('x' + c);
      }
  return out;
}

std::vector<AxisOrientation> allAxisOrientations() {
  std::vector<AxisOrientation> out;
  std::array<int, 3> perm{0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs) {
      AxisOrientation o;
      o.m.fill(0);
      for (int r = 0; r < 3; ++r) o.m[r * 3 + perm[r]] = (signs >> r) & 1 ? -1 : 1;
      out.push_back(o);
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return out;  // perm 0 1 2 with signs 0 comes first: the identity
}

std::vector<OrientationScore> itkimg::rankOrientations(FloatImage* t, FloatImage* a, const itk::Point<double, 3>& ct,
                                                       const itk::Point<double, 3>& ca) {
  std::vector<OrientationScore> scores;
  for (const AxisOrientation& o : allAxisOrientations()) {
    auto moved = itkimg::reframed<FloatImage>(a, o, ca, ct);
    using Resample = itk::ResampleImageFilter<FloatImage, FloatImage>;
    auto resample = Resample::New();
    resample->SetInput(moved);
    resample->SetReferenceImage(t);
    resample->UseReferenceImageOn();
    resample->SetDefaultPixelValue(-1000.0f);
    resample->Update();
    scores.push_back({o, itkimg::correlation(t, resample->GetOutput())});
  }
  std::stable_sort(scores.begin(), scores.end(),
                   [](const OrientationScore& x, const OrientationScore& y) { return x.correlation > y.correlation; });
  return scores;
}

std::vector<OrientationScore> rankAxisOrientations(const Volume& target, const Volume& atlas, double voxelMm) {
  using namespace itkimg;
  auto fullTarget = toFloatImage(target);
  auto fullAtlas = toFloatImage(atlas);
  FloatImage::Pointer t = downsample(fullTarget, voxelMm);
  FloatImage::Pointer a = downsample(fullAtlas, voxelMm);
  return rankOrientations(t, a, centreAbove(t, -500.0f, "the target"), centreAbove(a, -500.0f, "the atlas"));
}

}  // namespace fivrs::autoseg
