#include "ItkImages.h"

#include <itkImageRegionConstIteratorWithIndex.h>
#include <itkLinearInterpolateImageFunction.h>
#include <itkResampleImageFilter.h>
#include <itkSmoothingRecursiveGaussianImageFilter.h>

#include <algorithm>
#include <cmath>

#include "AutosegTypes.h"

namespace fivrs::autoseg::itkimg {

void setGeometry(itk::ImageBase<3>* image, const ImageGeometry& g) {
  itk::ImageBase<3>::RegionType region;
  itk::ImageBase<3>::SpacingType spacing;
  itk::ImageBase<3>::PointType origin;
  itk::ImageBase<3>::DirectionType direction;
  for (unsigned a = 0; a < 3; ++a) {
    region.SetSize(a, static_cast<itk::SizeValueType>(g.dims[a]));
    spacing[a] = g.spacing[a];
    origin[a] = g.origin[a];
    for (unsigned c = 0; c < 3; ++c) direction(a, c) = g.direction[a * 3 + c];
  }
  image->SetRegions(region);
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  image->SetDirection(direction);
}

ImageGeometry geometryOf(const itk::ImageBase<3>* image) {
  ImageGeometry g;
  const auto size = image->GetLargestPossibleRegion().GetSize();
  for (unsigned a = 0; a < 3; ++a) {
    g.dims[a] = static_cast<int>(size[a]);
    g.spacing[a] = image->GetSpacing()[a];
    g.origin[a] = image->GetOrigin()[a];
    for (unsigned c = 0; c < 3; ++c) g.direction[a * 3 + c] = image->GetDirection()(a, c);
  }
  return g;
}

FloatImage::Pointer toFloatImage(const Volume& volume) {
  auto image = FloatImage::New();
  setGeometry(image, volume.geometry());
  image->Allocate();
  float* dst = image->GetBufferPointer();
  dispatchScalars(volume, [&](const auto* src) {
    for (std::size_t n = 0; n < volume.voxelCount(); ++n) dst[n] = static_cast<float>(src[n]);
  });
  return image;
}

LabelImage::Pointer toLabelImage(const Volume& labels) {
  auto image = LabelImage::New();
  setGeometry(image, labels.geometry());
  image->Allocate();
  std::copy(labels.bytes().begin(), labels.bytes().end(), image->GetBufferPointer());
  return image;
}

double finestSpacing(const itk::ImageBase<3>* image) {
  const auto s = image->GetSpacing();
  return std::min({s[0], s[1], s[2]});
}

double longestSideMm(const itk::ImageBase<3>* image) {
  const auto size = image->GetLargestPossibleRegion().GetSize();
  double side = 0;
  for (unsigned a = 0; a < 3; ++a) side = std::max(side, size[a] * image->GetSpacing()[a]);
  return side;
}

FloatImage::Pointer downsample(FloatImage* image, double spacing) {
  const auto oldSpacing = image->GetSpacing();
  if (spacing <= finestSpacing(image) * 1.05) return image;
  using Smooth = itk::SmoothingRecursiveGaussianImageFilter<FloatImage, FloatImage>;
  auto smooth = Smooth::New();
  smooth->SetInput(image);
  Smooth::SigmaArrayType sigma;
  for (unsigned a = 0; a < 3; ++a) sigma[a] = 0.4 * std::max(spacing, oldSpacing[a]);
  smooth->SetSigmaArray(sigma);

  const auto oldSize = image->GetLargestPossibleRegion().GetSize();
  FloatImage::SizeType size;
  FloatImage::SpacingType newSpacing;
  itk::ContinuousIndex<double, 3> firstCentre;  // new voxel 0's centre, in old index units
  for (unsigned a = 0; a < 3; ++a) {
    const double s = std::max(spacing, oldSpacing[a]);
    newSpacing[a] = s;
    size[a] = static_cast<itk::SizeValueType>(std::max(1.0, std::round(oldSize[a] * oldSpacing[a] / s)));
    firstCentre[a] = -0.5 + 0.5 * s / oldSpacing[a];  // the boxes' corners coincide
  }
  FloatImage::PointType origin;
  image->TransformContinuousIndexToPhysicalPoint(firstCentre, origin);

  using Resample = itk::ResampleImageFilter<FloatImage, FloatImage>;
  auto resample = Resample::New();
  resample->SetInput(smooth->GetOutput());
  resample->SetSize(size);
  resample->SetOutputSpacing(newSpacing);
  resample->SetOutputOrigin(origin);
  resample->SetOutputDirection(image->GetDirection());
  resample->SetDefaultPixelValue(static_cast<float>(-1000));
  resample->Update();
  FloatImage::Pointer out = resample->GetOutput();
  out->DisconnectPipeline();
  return out;
}

itk::Point<double, 3> centreAbove(const FloatImage* image, float threshold, const std::string& what) {
  itk::ImageRegionConstIteratorWithIndex<FloatImage> it(image, image->GetLargestPossibleRegion());
  double sum[3] = {0, 0, 0};
  double count = 0;
  for (; !it.IsAtEnd(); ++it) {
    if (it.Get() <= threshold) continue;
    const auto idx = it.GetIndex();
    for (unsigned a = 0; a < 3; ++a) sum[a] += static_cast<double>(idx[a]);
    count += 1;
  }
  if (count == 0)
    throw AutosegError(what + " has no voxel above " + std::to_string(static_cast<int>(threshold)) +
                       " HU: nothing but air to register; check that it is a CT or a labelled case");
  itk::ContinuousIndex<double, 3> c;
  for (unsigned a = 0; a < 3; ++a) c[a] = sum[a] / count;
  itk::Point<double, 3> p;
  image->TransformContinuousIndexToPhysicalPoint(c, p);
  return p;
}

double correlation(const FloatImage* a, const FloatImage* b) {
  const std::size_t n = a->GetLargestPossibleRegion().GetNumberOfPixels();
  const float* pa = a->GetBufferPointer();
  const float* pb = b->GetBufferPointer();
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sa += pa[i];
    sb += pb[i];
    saa += double(pa[i]) * pa[i];
    sbb += double(pb[i]) * pb[i];
    sab += double(pa[i]) * pb[i];
  }
  const double N = static_cast<double>(n);
  const double va = saa - sa * sa / N, vb = sbb - sb * sb / N;
  if (va <= 1e-9 * N || vb <= 1e-9 * N) return 0;
  return (sab - sa * sb / N) / std::sqrt(va * vb);
}

}  // namespace fivrs::autoseg::itkimg
