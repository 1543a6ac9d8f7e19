#pragma once
// Anatomies and inputs for drilling tests and benchmarks, built in code: a solid bone block with its corner at
// the LPS origin (as the acceptance fixture), optionally with a critical "facial nerve" bar.
#include <cmath>
#include <functional>
#include <memory>

#include "core/Dataset.h"
#include "sim/streams/DrillInput.h"

namespace fivrs::test {

// A cube of `sizeMm` at voxel size h, label 1 "Bone" everywhere. `paint` may relabel voxels
// (given their centre in mm) with label 2, the critical "Facial nerve".
inline std::shared_ptr<Dataset> makeBlock(double sizeMm, double h,
                                          std::function<bool(double, double, double)> nerve = {}) {
  const int n = int(std::lround(sizeMm / h));
  ImageGeometry g;
  g.dims = {n, n, n};
  g.spacing = {h, h, h};
  auto d = std::make_shared<Dataset>();
  d->id = d->name = "block";
  d->format = "seg.nrrd";
  d->segmentation = std::make_shared<Segmentation>(g, 1);
  d->image = d->segmentation->layerPtr(0);
  uint8_t* lab = d->segmentation->layer(0).data<uint8_t>();
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        lab[g.linearIndex(i, j, k)] = nerve && nerve(i * h, j * h, k * h) ? 2 : 1;
  Segment bone;
  bone.id = "bone"; bone.name = "Bone"; bone.labelValue = 1;
  Segment facial;
  facial.id = "nerve"; facial.name = "Facial nerve"; facial.labelValue = 2; facial.critical = true;
  facial.material = TissueMaterial::Nerve; facial.hardness = defaultHardness(TissueMaterial::Nerve);
  d->segmentation->segments() = {bone, facial};
  return d;
}

inline sim::DrillInput inputAt(const Vec3& tip, const Vec3& axis, bool on, double speed = 1.0) {
  sim::DrillInput in;
  in.goal = sim::Pose::fromTipAndAxis(tip, axis);
  in.drillOn = on;
  in.speed = speed;
  return in;
}

}  // namespace fivrs::test
