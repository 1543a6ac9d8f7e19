#include "SegmentationResampler.h"

#include <cmath>

namespace fivrs {

ResampleResult resampleSegmentationOnto(const Segmentation& source, const ImageGeometry& reference) {
  ResampleResult r;
  const ImageGeometry& src = source.geometry();
  if (src.sameGrid(reference)) {
    r.segmentation = std::make_shared<Segmentation>(source);
    return r;
  }
  r.resampled = true;
  auto out = std::make_shared<Segmentation>(reference, source.layerCount());
  out->segments() = source.segments();
  // Walk the reference grid; each voxel centre takes the label of the nearest source voxel.
  // The index mapping is affine, so step along i with a constant increment.
  const Vec3 o = src.physicalToIndex(reference.indexToPhysical({0, 0, 0}));
  const Vec3 ei = src.physicalToIndex(reference.indexToPhysical({1, 0, 0}));
  const Vec3 di{ei[0] - o[0], ei[1] - o[1], ei[2] - o[2]};
  for (int l = 0; l < source.layerCount(); ++l) {
    const uint8_t* in = source.layer(l).data<uint8_t>();
    uint8_t* dst = out->layer(l).data<uint8_t>();
    for (int k = 0; k < reference.dims[2]; ++k)
      for (int j = 0; j < reference.dims[1]; ++j) {
        Vec3 f = src.physicalToIndex(reference.indexToPhysical({0.0, double(j), double(k)}));
        uint8_t* row = dst + reference.linearIndex(0, j, k);
        for (int i = 0; i < reference.dims[0]; ++i, f[0] += di[0], f[1] += di[1], f[2] += di[2]) {
          const Index3 n{int(std::lround(f[0])), int(std::lround(f[1])), int(std::lround(f[2]))};
          if (!src.contains(n)) continue;
          row[i] = in[src.linearIndex(n[0], n[1], n[2])];
        }
      }
  }
  r.segmentation = out;
  return r;
}

bool attachSegmentation(Dataset& reference, const Dataset& source, std::string* error) {
  if (!source.segmentation) {
    if (error) *error = "'" + source.name + "' holds no segmentation to show on '" + reference.name + "'";
    return false;
  }
  ResampleResult r = resampleSegmentationOnto(*source.segmentation, reference.geometry());
  bool any = false;
  for (int l = 0; l < r.segmentation->layerCount() && !any; ++l) {
    const Volume& layer = r.segmentation->layer(l);
    const uint8_t* p = layer.data<uint8_t>();
    for (std::size_t v = 0; v < layer.voxelCount() && !any; ++v) any = p[v] != 0;
  }
  if (!any && !source.segmentation->segments().empty()) {
    if (error) *error = "'" + source.name + "' does not overlap '" + reference.name +
                        "': its segments lie outside the volume; check that it belongs to this scan";
    return false;
  }
  reference.segmentation = r.segmentation;
  if (r.resampled)
    reference.warnings.push_back({"resampled", "segmentation '" + source.name +
                                                   "' was on another grid and was resampled (nearest neighbour) onto this volume"});
  return true;
}

}  // namespace fivrs
