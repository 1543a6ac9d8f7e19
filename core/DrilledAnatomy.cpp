#include "DrilledAnatomy.h"

namespace fivrs {

std::shared_ptr<Dataset> drilledAnatomy(const Dataset& anatomy, const std::vector<uint8_t>& removed) {
  auto out = std::make_shared<Dataset>(anatomy);
  const std::size_t n = anatomy.geometry().voxelCount();
  if (anatomy.segmentation) {
    auto seg = std::make_shared<Segmentation>(*anatomy.segmentation);
    for (int l = 0; l < seg->layerCount(); ++l) {
      uint8_t* labels = seg->layer(l).data<uint8_t>();
      for (std::size_t v = 0; v < n && v < removed.size(); ++v)
        if (removed[v]) labels[v] = 0;
    }
    if (anatomy.image == anatomy.segmentation->layerPtr(0)) out->image = seg->layerPtr(0);
    out->segmentation = seg;
  }
  auto occupancy = std::make_shared<Volume>(anatomy.geometry(), ScalarType::UInt8);
  uint8_t* occ = occupancy->data<uint8_t>();
  for (std::size_t v = 0; v < n; ++v) occ[v] = v < removed.size() && removed[v] ? 0 : 255;
  out->occupancy = occupancy;
  return out;
}

}  // namespace fivrs
