#pragma once
// A synthetic scene for render tests, defined in LPS mm so every grid size shows the same
// anatomy: a posterior wall of "bone" (label 1), a "ball" (label 2) in front of it that shadows
// the wall under the key light (upper left), and a thin "nerve" rod (label 3) lying on the wall.
// The CT (int16 HU) follows the labels: bone 1400, ball 900, nerve 40, air -1000.
#include <cmath>
#include <memory>

#include "core/Dataset.h"

namespace fivrs::test {

inline int sceneLabelAt(const Vec3& p) {
  const double bx = p[0] + 4, by = p[1] + 6, bz = p[2] - 4;
  if (bx * bx + by * by + bz * bz < 11.0 * 11.0) return 2;
  if (std::abs(p[2] + 12) < 2.2 && std::abs(p[1] - 7.5) < 2.2 && std::abs(p[0]) < 26) return 3;
  if (p[1] > 9.0 && p[1] < 24.0 && std::abs(p[0]) < 28 && std::abs(p[2]) < 28) return 1;
  return 0;
}

// n^3 voxels over a 64 mm cube centred on the origin.
inline std::shared_ptr<Dataset> makeRenderScene(int n, bool withCt = true, bool withLabels = true) {
  ImageGeometry g;
  g.dims = {n, n, n};
  const double s = 64.0 / n;
  g.spacing = {s, s, s};
  const double h = 0.5 * (n - 1) * s;
  g.origin = {-h, -h, -h};
  auto d = std::make_shared<Dataset>();
  d->id = d->name = "render-scene";
  d->modality = withCt ? "CT" : "SEG";
  d->format = "demo";
  d->image = std::make_shared<Volume>(g, withCt ? ScalarType::Int16 : ScalarType::UInt8);
  uint8_t* lab = nullptr;
  if (withLabels) {
    d->segmentation = std::make_shared<Segmentation>(g, 1);
    lab = d->segmentation->layer(0).data<uint8_t>();
  }
  int16_t* ct = d->image->data<int16_t>();
  uint8_t* img8 = d->image->data<uint8_t>();
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int l = sceneLabelAt(g.indexToPhysical({double(i), double(j), double(k)}));
        const std::size_t v = g.linearIndex(i, j, k);
        if (ct) ct[v] = static_cast<int16_t>(l == 1 ? 1400 : l == 2 ? 900 : l == 3 ? 40 : -1000);
        if (img8) img8[v] = static_cast<uint8_t>(l);
        if (lab) lab[v] = static_cast<uint8_t>(l);
      }
  if (withLabels) {
    Segment bone, ball, nerve;
    bone.id = "Segment_1", bone.name = "Bone", bone.labelValue = 1, bone.color = {0.95, 0.92, 0.80};
    ball.id = "Segment_2", ball.name = "Ball", ball.labelValue = 2, ball.color = {0.85, 0.20, 0.15};
    nerve.id = "Segment_3", nerve.name = "Facial_Nerve", nerve.labelValue = 3, nerve.color = {0.95, 0.85, 0.2};
    nerve.critical = true;
    d->segmentation->segments() = {bone, ball, nerve};
  }
  return d;
}

// Removes a sphere of material (the drill's burr) from the occupancy volume, with a one-voxel
// fractional rim like the drilling model's, and returns the voxel box it touched.
inline VoxelBox carveSphere(Dataset& d, const Vec3& centre, double radiusMm) {
  const ImageGeometry& g = d.geometry();
  if (!d.occupancy) {
    d.occupancy = std::make_shared<Volume>(g, ScalarType::UInt8);
    std::fill(d.occupancy->bytes().begin(), d.occupancy->bytes().end(), uint8_t(255));
  }
  uint8_t* occ = d.occupancy->data<uint8_t>();
  const Vec3 c = g.physicalToIndex(centre);
  const double rv = radiusMm / g.spacing[0];
  VoxelBox box;
  for (int a = 0; a < 3; ++a) {
    box.lo[a] = std::max(0, int(std::floor(c[a] - rv - 1)));
    box.hi[a] = std::min(g.dims[a] - 1, int(std::ceil(c[a] + rv + 1)));
  }
  for (int k = box.lo[2]; k <= box.hi[2]; ++k)
    for (int j = box.lo[1]; j <= box.hi[1]; ++j)
      for (int i = box.lo[0]; i <= box.hi[0]; ++i) {
        const double dist = std::sqrt((i - c[0]) * (i - c[0]) + (j - c[1]) * (j - c[1]) + (k - c[2]) * (k - c[2]));
        const double keep = std::clamp(dist - rv + 0.5, 0.0, 1.0);  // 0 inside, 1 outside
        uint8_t& o = occ[g.linearIndex(i, j, k)];
        o = std::min<uint8_t>(o, static_cast<uint8_t>(std::lround(255 * keep)));
      }
  return box;
}

}  // namespace fivrs::test
