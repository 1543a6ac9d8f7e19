#include "Segmentation.h"

#include <array>
#include <stdexcept>

namespace fivrs {

Segmentation::Segmentation(const ImageGeometry& geometry, int layerCount) : geometry_(geometry) {
  for (int l = 0; l < layerCount; ++l) addLayer();
}

Segmentation::Segmentation(const Segmentation& other) : geometry_(other.geometry_), segments_(other.segments_) {
  layers_.reserve(other.layers_.size());
  for (const auto& l : other.layers_) layers_.push_back(std::make_shared<Volume>(*l));
}

Segmentation& Segmentation::operator=(const Segmentation& other) {
  if (this != &other) *this = Segmentation(other);
  return *this;
}

void Segmentation::addLayer() { layers_.push_back(std::make_shared<Volume>(geometry_, ScalarType::UInt8)); }

void Segmentation::checkLayer(const std::shared_ptr<Volume>& layer) const {
  if (!layer || layer->scalarType() != ScalarType::UInt8 || layer->geometry().dims != geometry_.dims ||
      layer->bytes().size() != geometry_.voxelCount())
    throw std::invalid_argument("a segmentation layer must be a uint8 volume on the segmentation's grid");
}

void Segmentation::addLayer(std::shared_ptr<Volume> layer) {
  checkLayer(layer);
  layers_.push_back(std::move(layer));
}

void Segmentation::setLayer(int index, std::shared_ptr<Volume> layer) {
  checkLayer(layer);
  layers_.at(static_cast<std::size_t>(index)) = std::move(layer);
}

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
    const uint8_t* p = layers_[l]->data<uint8_t>();
    const std::size_t n = layers_[l]->voxelCount();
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
