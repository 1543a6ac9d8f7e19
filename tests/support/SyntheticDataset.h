#pragma once
// Small data sets built in code for tests that need exact control over every voxel.
#include <memory>

#include "core/Dataset.h"

namespace fivrs::test {

// An int16 CT-like volume (value = 10*i + j, so every voxel is identifiable) with a uint8 label
// layer: a box of label 1 ("Bone", red) and a box of label 2 ("Facial nerve", yellow, critical).
inline std::shared_ptr<Dataset> makeBoxesDataset(Index3 dims = {20, 16, 12},
                                                  Vec3 spacing = {1.0, 1.0, 2.0}) {
  ImageGeometry g;
  g.dims = dims;
  g.spacing = spacing;
  g.origin = {-10.0, -8.0, -12.0};
  auto d = std::make_shared<Dataset>();
  d->id = d->name = "boxes";
  d->modality = "CT";
  d->format = "demo";
  d->image = std::make_shared<Volume>(g, ScalarType::Int16);
  d->segmentation = std::make_shared<Segmentation>(g, 1);
  int16_t* ct = d->image->data<int16_t>();
  uint8_t* lab = d->segmentation->layer(0).data<uint8_t>();
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        const std::size_t n = g.linearIndex(i, j, k);
        ct[n] = static_cast<int16_t>(10 * i + j);
        if (i >= 2 && i < 8 && j >= 2 && j < 8 && k >= 2 && k < 8) lab[n] = 1;
        if (i >= 12 && i < 16 && j >= 10 && j < 14 && k >= 4 && k < 6) lab[n] = 2;
      }
  Segment bone;
  bone.id = "Segment_1"; bone.name = "Bone"; bone.labelValue = 1; bone.color = {1, 0, 0};
  Segment nerve;
  nerve.id = "Segment_2"; nerve.name = "Facial nerve"; nerve.labelValue = 2;
  nerve.color = {1, 1, 0}; nerve.critical = true;
  nerve.material = TissueMaterial::Nerve; nerve.hardness = defaultHardness(TissueMaterial::Nerve);
  d->segmentation->segments() = {bone, nerve};
  return d;
}

}  // namespace fivrs::test
