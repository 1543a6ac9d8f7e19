#include "IslandsEffect.h"

#include <itkConnectedComponentImageFilter.h>
#include <itkRelabelComponentImageFilter.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ItkBridge.h"

namespace fivrs::editor {

using itkbridge::MaskImage;
using LabelImage = itk::Image<unsigned int, 3>;

IslandsEffect::IslandsEffect(IslandsMode mode, double minMm3) : mode_(mode), minMm3_(minMm3) {
  if (!(minMm3 >= 0) || !std::isfinite(minMm3))
    throw std::invalid_argument("the island size must be a volume in mm3 of 0 or more");
}

std::string IslandsEffect::describe() const {
  std::ostringstream s;
  if (mode_ == IslandsMode::KeepLargest) s << "keep largest island";
  else if (mode_ == IslandsMode::RemoveSmaller) s << "remove islands under " << minMm3_ << " mm3";
  else s << "split islands of " << minMm3_ << " mm3 or more";
  return s.str();
}

EffectResult IslandsEffect::apply(const EffectInput& input, const Progress& progress) const {
  const ImageGeometry& g = input.segment.geometry();
  EffectResult out{BinaryMask(g), {}};
  // Components never leave the segment's bounding box: label only that.
  const VoxelBox box = input.segment.bounds();
  if (box.empty()) return out;
  auto components = itk::ConnectedComponentImageFilter<MaskImage, LabelImage>::New();
  components->SetInput(itkbridge::toItk(input.segment, box));
  components->SetFullyConnected(false);
  auto relabel = itk::RelabelComponentImageFilter<LabelImage, LabelImage>::New();
  relabel->SetInput(components->GetOutput());
  // An island of n voxels has n * voxel volume mm3; it stays when that is >= minMm3. The epsilon
  // keeps a size that is exactly a whole number of voxels from rounding up to the next.
  const double voxels = minMm3_ / g.voxelVolumeMm3();
  const auto minVoxels = static_cast<itk::SizeValueType>(std::max(0.0, std::ceil(voxels - 1e-9)));
  if (mode_ != IslandsMode::KeepLargest) relabel->SetMinimumObjectSize(minVoxels);
  itkbridge::runFilter(relabel, progress.part(0, 0.9));

  const LabelImage* labels = relabel->GetOutput();
  // Relabelled 1 = largest; 0 = background or dropped as too small.
  if (mode_ == IslandsMode::Split) {
    const unsigned count = static_cast<unsigned>(relabel->GetNumberOfObjects());
    itkbridge::fromItk(labels, box, out.segment, [](unsigned v) { return v == 1; });
    for (unsigned label = 2; label <= count; ++label) {
      BinaryMask island(g);
      itkbridge::fromItk(labels, box, island, [label](unsigned v) { return v == label; });
      out.newSegments.push_back(std::move(island));
      progress.set(0.9 + 0.1 * label / count);
    }
  } else if (mode_ == IslandsMode::KeepLargest) {
    itkbridge::fromItk(labels, box, out.segment, [](unsigned v) { return v == 1; });
  } else {
    itkbridge::fromItk(labels, box, out.segment, [](unsigned v) { return v != 0; });
  }
  progress.set(1);
  return out;
}

}  // namespace fivrs::editor
