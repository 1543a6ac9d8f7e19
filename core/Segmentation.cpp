#include "Segmentation.h"

#include <array>

namespace fivrs {

Segmentation::Segmentation(const ImageGeometry& geometry, int layerCount) : geometry_(geometry) {
  for (int l = 0; l < layerCount; ++l) addLayer();
}

void Segmentation::addLayer() { layers_.emplace_back(geometry_, ScalarType::UInt8); }

int Segmentation::findSegment(int layer, int labelValue) const {
  for (std::size_t s = 0; s < segments_.size(); ++s)
    if (segments_[s].layer == layer && segments_[s].labelValue == labelValue)
      return static_cast<int>(s);
  return -1;
}

std::vector<std::size_t> Segmentation::voxelCounts() const {
  // One histogram pass per layer, then look each segment up: O(voxels), not O(voxels * segments).
  std::vector<std::array<std::size_t, 256>> histograms(layers_.size());
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    histograms[l].fill(0);
    const uint8_t* p = layers_[l].data<uint8_t>();
    const std::size_t n = layers_[l].voxelCount();
    for (std::size_t v = 0; v < n; ++v) ++histograms[l][p[v]];
  }
  std::vector<std::size_t> counts(segments_.size(), 0);
  for (std::size_t s = 0; s < segments_.size(); ++s) {
    const Segment& seg = segments_[s];
    if (seg.layer >= 0 && seg.layer < layerCount() && seg.labelValue > 0 && seg.labelValue < 256)
      counts[s] = histograms[seg.layer][seg.labelValue];
  }
  return counts;
}

}  // namespace fivrs
