#include "FillBetweenSlicesEffect.h"

#include <itkSignedMaurerDistanceMapImageFilter.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include "ItkBridge.h"

namespace fivrs::editor {

using itkbridge::DistanceSlice;
using itkbridge::SliceImage;

namespace {

// Which slices along `axis` hold any segment voxel.
std::vector<bool> drawnSlices(const BinaryMask& mask, int axis) {
  const ImageGeometry& g = mask.geometry();
  std::vector<bool> drawn(static_cast<std::size_t>(g.dims[axis]), false);
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i)
        if (mask.at(i, j, k)) drawn[static_cast<std::size_t>(axis == 0 ? i : axis == 1 ? j : k)] = true;
  return drawn;
}

// A rectangle of one slice: the in-plane axes u < v and their index ranges.
struct Plane {
  int axis, u, v;
  Index3 lo, hi;  // lo/hi on u and v are used; on axis they are ignored
  Index3 voxel(int s, int a, int b) const {
    Index3 p{};
    p[axis] = s;
    p[u] = a;
    p[v] = b;
    return p;
  }
};

// The slice's signed distance map (<= 0 inside, mm) over the plane's rectangle, row by row.
std::vector<float> sliceDistance(const BinaryMask& mask, const Plane& pl, int s, const Progress& progress) {
  const ImageGeometry& g = mask.geometry();
  auto image = SliceImage::New();
  SliceImage::RegionType region;
  region.SetSize(0, static_cast<itk::SizeValueType>(pl.hi[pl.u] - pl.lo[pl.u] + 1));
  region.SetSize(1, static_cast<itk::SizeValueType>(pl.hi[pl.v] - pl.lo[pl.v] + 1));
  SliceImage::SpacingType spacing;
  spacing[0] = g.spacing[pl.u];
  spacing[1] = g.spacing[pl.v];
  image->SetRegions(region);
  image->SetSpacing(spacing);
  image->Allocate();
  unsigned char* p = image->GetBufferPointer();
  std::size_t inside = 0;
  for (int b = pl.lo[pl.v]; b <= pl.hi[pl.v]; ++b)
    for (int a = pl.lo[pl.u]; a <= pl.hi[pl.u]; ++a) {
      const Index3 x = pl.voxel(s, a, b);
      *p = mask.at(x[0], x[1], x[2]) ? 1 : 0;
      inside += *p++;
    }
  const std::size_t n = region.GetNumberOfPixels();
  // A slice filled edge to edge has no boundary to measure from: everything is deep inside.
  if (inside == n) return std::vector<float>(n, -std::numeric_limits<float>::max() / 4);
  auto distance = itk::SignedMaurerDistanceMapImageFilter<SliceImage, DistanceSlice>::New();
  distance->SetInput(image);
  distance->SetUseImageSpacing(true);
  distance->SetSquaredDistance(false);
  distance->SetInsideIsPositive(false);
  distance->SetBackgroundValue(0);
  itkbridge::runFilter(distance, progress);
  const float* d = distance->GetOutput()->GetBufferPointer();
  return std::vector<float>(d, d + n);
}

}  // namespace

int fillAxisOf(const BinaryMask& mask) {
  int best = -1;
  std::size_t bestGaps = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const auto drawn = drawnSlices(mask, axis);
    const auto first = std::find(drawn.begin(), drawn.end(), true);
    if (first == drawn.end()) return -1;
    const auto last = std::find(drawn.rbegin(), drawn.rend(), true).base();
    const auto gaps = static_cast<std::size_t>(std::count(first, last, false));
    if (gaps > bestGaps) {
      bestGaps = gaps;
      best = axis;
    }
  }
  return best;
}

FillBetweenSlicesEffect::FillBetweenSlicesEffect(int axis) : axis_(axis) {
  if (axis < -1 || axis > 2) throw std::invalid_argument("the slice axis must be 0, 1, 2 or -1 (automatic)");
}

std::string FillBetweenSlicesEffect::describe() const {
  return axis_ < 0 ? std::string("fill between slices") : "fill between slices along axis " + std::to_string(axis_);
}

EffectResult FillBetweenSlicesEffect::apply(const EffectInput& input, const Progress& progress) const {
  const BinaryMask& mask = input.segment;
  EffectResult out{mask, {}};
  const int axis = axis_ >= 0 ? axis_ : fillAxisOf(mask);
  if (axis < 0) return out;
  const ImageGeometry& g = mask.geometry();
  Plane pl{axis, axis == 0 ? 1 : 0, axis == 2 ? 1 : 2, {}, {}};
  // Outside the segment's in-plane box padded by one voxel every blend is at least one voxel
  // outside: nothing there can be filled.
  const VoxelBox box = padBox(mask.bounds(), {1, 1, 1}, g);
  if (box.empty()) return out;
  pl.lo = box.lo;
  pl.hi = box.hi;
  // A voxel is inside where the blend is below half the smaller in-plane spacing: the map is 0 on
  // the boundary voxels inside and at least one spacing on the first voxels outside, so a slice
  // drawn twice is reproduced exactly.
  const float inside = static_cast<float>(std::min(g.spacing[pl.u], g.spacing[pl.v]) / 2);
  const auto drawn = drawnSlices(mask, axis);
  std::vector<int> keys;
  for (int s = 0; s < g.dims[axis]; ++s)
    if (drawn[static_cast<std::size_t>(s)]) keys.push_back(s);
  for (std::size_t pair = 0; pair + 1 < keys.size(); ++pair) {
    const int s0 = keys[pair], s1 = keys[pair + 1];
    if (s1 - s0 < 2) continue;
    const Progress step = progress.part(double(pair) / double(keys.size() - 1), double(pair + 1) / double(keys.size() - 1));
    const auto d0 = sliceDistance(mask, pl, s0, step.part(0, 0.4));
    const auto d1 = sliceDistance(mask, pl, s1, step.part(0.4, 0.8));
    for (int s = s0 + 1; s < s1; ++s) {
      const float t = static_cast<float>(s - s0) / static_cast<float>(s1 - s0);
      std::size_t n = 0;
      for (int b = pl.lo[pl.v]; b <= pl.hi[pl.v]; ++b)
        for (int a = pl.lo[pl.u]; a <= pl.hi[pl.u]; ++a, ++n)
          if ((1 - t) * d0[n] + t * d1[n] <= inside) {
            const Index3 x = pl.voxel(s, a, b);
            out.segment.set(x[0], x[1], x[2], true);
          }
    }
    step.set(1);
  }
  return out;
}

}  // namespace fivrs::editor
