#include "MarginEffect.h"

#include <itkSignedMaurerDistanceMapImageFilter.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ItkBridge.h"

namespace fivrs::editor {

using itkbridge::DistanceImage;
using itkbridge::MaskImage;

namespace {

// Voxels per axis a distance of mm can reach, plus one so the box edge is never reached.
Index3 reach(const ImageGeometry& g, double mm) {
  Index3 pad;
  for (int a = 0; a < 3; ++a) pad[a] = static_cast<int>(std::ceil(mm / g.spacing[a])) + 1;
  return pad;
}

// The distance in mm from each voxel of `box` to the nearest seed voxel inside `box`, where the
// seed is the mask (or, with invert, what is not the mask). Returns null when no seed is there.
DistanceImage::Pointer distanceToSeed(const BinaryMask& mask, const VoxelBox& box, bool invert,
                                      const Progress& progress) {
  auto seed = itkbridge::toItk(mask, box, invert);
  bool any = false;
  const auto* p = seed->GetBufferPointer();
  for (std::size_t n = 0, count = box.voxelCount(); n < count && !any; ++n) any = p[n] != 0;
  if (!any) return nullptr;
  auto distance = itk::SignedMaurerDistanceMapImageFilter<MaskImage, DistanceImage>::New();
  distance->SetInput(seed);
  distance->SetUseImageSpacing(true);
  distance->SetSquaredDistance(false);
  distance->SetInsideIsPositive(false);
  distance->SetBackgroundValue(0);
  itkbridge::runFilter(distance, progress);
  // Outside the seed the map is the distance to the nearest seed voxel (that one is always on the
  // seed's boundary, where the map is measured from); inside the seed it is <= 0.
  return distance->GetOutput();
}

// A hair above mm, so a voxel exactly mm away (a common case on regular grids) is within.
double within(double mm) { return mm * (1 + 1e-6); }

}  // namespace

BinaryMask growByDistance(const BinaryMask& mask, double mm, const Progress& progress) {
  BinaryMask out = mask;
  const VoxelBox box = padBox(mask.bounds(), reach(mask.geometry(), mm), mask.geometry());
  if (box.empty()) return out;
  const auto d = distanceToSeed(mask, box, false, progress);
  const double limit = within(mm);
  itkbridge::fromItk(d.GetPointer(), box, out, [limit](float v) { return v <= limit; });
  return out;
}

MarginEffect::MarginEffect(double mm) : mm_(mm) {
  if (!std::isfinite(mm) || mm == 0) throw std::invalid_argument("the margin must be a distance in mm other than 0");
}

std::string MarginEffect::describe() const {
  std::ostringstream s;
  s << (mm_ > 0 ? "grow " : "shrink ") << std::fabs(mm_) << " mm";
  return s.str();
}

EffectResult MarginEffect::apply(const EffectInput& input, const Progress& progress) const {
  if (mm_ > 0) return {growByDistance(input.segment, mm_, progress), {}};
  // Shrinking keeps the segment voxels farther than |mm| from every non-segment voxel. Those that
  // matter lie within |mm| of the segment, so the segment's box padded by the reach is enough.
  const BinaryMask& seg = input.segment;
  const VoxelBox box = padBox(seg.bounds(), reach(seg.geometry(), -mm_), seg.geometry());
  EffectResult out{seg, {}};
  if (box.empty()) return out;
  const auto d = distanceToSeed(seg, box, true, progress);
  if (!d) return out;  // the segment fills the grid: no edge to shrink from
  const double limit = within(-mm_);
  const float* p = d->GetBufferPointer();
  for (int k = box.lo[2]; k <= box.hi[2]; ++k)
    for (int j = box.lo[1]; j <= box.hi[1]; ++j)
      for (int i = box.lo[0]; i <= box.hi[0]; ++i, ++p)
        if (seg.at(i, j, k) && *p <= limit) out.segment.set(i, j, k, false);
  return out;
}

}  // namespace fivrs::editor
