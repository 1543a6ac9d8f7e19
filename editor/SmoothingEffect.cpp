#include "SmoothingEffect.h"

#include <itkBinaryBallStructuringElement.h>
#include <itkBinaryMedianImageFilter.h>
#include <itkBinaryMorphologicalClosingImageFilter.h>
#include <itkBinaryMorphologicalOpeningImageFilter.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ItkBridge.h"

namespace fivrs::editor {

using itkbridge::MaskImage;
using Kernel = itk::BinaryBallStructuringElement<unsigned char, 3>;

Index3 smoothingRadius(const ImageGeometry& g, double kernelMm) {
  Index3 r;
  for (int a = 0; a < 3; ++a) {
    const int size = static_cast<int>(std::round((kernelMm / g.spacing[a] + 1) / 2)) * 2 - 1;
    r[a] = std::max(0, (size - 1) / 2);
  }
  return r;
}

SmoothingEffect::SmoothingEffect(SmoothingMethod method, double kernelMm) : method_(method), kernelMm_(kernelMm) {
  if (!(kernelMm > 0) || !std::isfinite(kernelMm))
    throw std::invalid_argument("the smoothing kernel size must be a size in mm above 0");
}

std::string SmoothingEffect::describe() const {
  std::ostringstream s;
  s << (method_ == SmoothingMethod::Median ? "median" : method_ == SmoothingMethod::Opening ? "opening" : "closing")
    << " " << kernelMm_ << " mm";
  return s.str();
}

namespace {

template <typename Filter> void setKernel(Filter* filter, const Index3& radius) {
  Kernel kernel;
  Kernel::SizeType size;
  for (unsigned a = 0; a < 3; ++a) size[a] = static_cast<itk::SizeValueType>(radius[a]);
  kernel.SetRadius(size);
  kernel.CreateStructuringElement();
  filter->SetKernel(kernel);
}

}  // namespace

EffectResult SmoothingEffect::apply(const EffectInput& input, const Progress& progress) const {
  const ImageGeometry& g = input.segment.geometry();
  const Index3 radius = smoothingRadius(g, kernelMm_);
  EffectResult out{input.segment, {}};
  if (radius == Index3{0, 0, 0}) return out;
  // Every method's result lies within the kernel radius of the segment; one voxel more keeps the
  // filters' image-border handling away from it.
  const VoxelBox box = padBox(input.segment.bounds(), {radius[0] + 1, radius[1] + 1, radius[2] + 1}, g);
  if (box.empty()) return out;
  const auto image = itkbridge::toItk(input.segment, box);
  MaskImage::Pointer result;
  if (method_ == SmoothingMethod::Median) {
    auto f = itk::BinaryMedianImageFilter<MaskImage, MaskImage>::New();
    MaskImage::SizeType r;
    for (unsigned a = 0; a < 3; ++a) r[a] = static_cast<itk::SizeValueType>(radius[a]);
    f->SetRadius(r);
    f->SetForegroundValue(1);
    f->SetBackgroundValue(0);
    f->SetInput(image);
    itkbridge::runFilter(f, progress);
    result = f->GetOutput();
  } else if (method_ == SmoothingMethod::Opening) {
    auto f = itk::BinaryMorphologicalOpeningImageFilter<MaskImage, MaskImage, Kernel>::New();
    setKernel(f.GetPointer(), radius);
    f->SetForegroundValue(1);
    f->SetBackgroundValue(0);
    f->SetInput(image);
    itkbridge::runFilter(f, progress);
    result = f->GetOutput();
  } else {
    auto f = itk::BinaryMorphologicalClosingImageFilter<MaskImage, MaskImage, Kernel>::New();
    setKernel(f.GetPointer(), radius);
    f->SetForegroundValue(1);
    f->SetSafeBorder(true);
    f->SetInput(image);
    itkbridge::runFilter(f, progress);
    result = f->GetOutput();
  }
  itkbridge::fromItk(result.GetPointer(), box, out.segment, [](unsigned char v) { return v != 0; });
  return out;
}

}  // namespace fivrs::editor
