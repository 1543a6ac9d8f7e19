#pragma once
// Synthetic grids and shapes for the segment editor's tests: every expected number follows from
// the geometry built here, nothing is read back from the code under test.
#include <cmath>
#include <memory>

#include "core/Segmentation.h"
#include "editor/BinaryMask.h"

namespace editortest {

using namespace fivrs;
using fivrs::editor::BinaryMask;

inline ImageGeometry grid(Index3 dims, Vec3 spacing, Vec3 origin = {0, 0, 0}) {
  ImageGeometry g;
  g.dims = dims;
  g.spacing = spacing;
  g.origin = origin;
  return g;
}

// Distance in mm between the centres of two voxels (axis-aligned grid).
inline double mmBetween(const ImageGeometry& g, const Index3& a, const Index3& b) {
  double s = 0;
  for (int x = 0; x < 3; ++x) s += std::pow((a[x] - b[x]) * g.spacing[x], 2);
  return std::sqrt(s);
}

// Voxels whose centre is within r mm of voxel c's centre (1e-9 mm of slack: 15 * 0.4 is not 6).
inline BinaryMask ball(const ImageGeometry& g, const Index3& c, double r) {
  BinaryMask m(g);
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i)
        if (mmBetween(g, {i, j, k}, c) <= r + 1e-9) m.set(i, j, k, true);
  return m;
}

// A box of voxels [lo, hi] inclusive.
inline BinaryMask block(const ImageGeometry& g, const Index3& lo, const Index3& hi) {
  BinaryMask m(g);
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) m.set(i, j, k, true);
  return m;
}

inline BinaryMask unite(BinaryMask a, const BinaryMask& b) {
  for (std::size_t n = 0; n < a.size(); ++n)
    if (b.at(n)) a.set(n, true);
  return a;
}

// A one-layer segmentation with the given segments' masks as labels 1, 2, ...
inline std::shared_ptr<Segmentation> segmentationOf(const ImageGeometry& g, std::initializer_list<const BinaryMask*> masks) {
  auto s = std::make_shared<Segmentation>(g, 1);
  int label = 1;
  for (const BinaryMask* m : masks) {
    Segment seg;
    seg.id = "Segment_" + std::to_string(label);
    seg.name = "s" + std::to_string(label);
    seg.labelValue = label;
    s->segments().push_back(seg);
    for (std::size_t n = 0; n < m->size(); ++n)
      if (m->at(n)) s->layer(0).bytes()[n] = static_cast<uint8_t>(label);
    ++label;
  }
  return s;
}

}  // namespace editortest
