#pragma once
// Label layers on a volume's grid and the segment table that names their values. Several layers
// exist only where segments overlap (3D Slicer's 4D seg.nrrd); most segmentations have one.
#include <cstdint>
#include <memory>
#include <vector>

#include "Segment.h"
#include "Volume.h"

namespace fivrs {

// Layers are held by shared_ptr so that a Volume elsewhere can BE a layer (a seg.nrrd's or ADF's
// `image` is its layer 0: one buffer, an edit of one is an edit of the other). Copying a
// Segmentation copies its layers: the copy shares nothing with the original.
class Segmentation {
 public:
  Segmentation() = default;
  explicit Segmentation(const ImageGeometry& geometry, int layerCount = 1);
  Segmentation(const Segmentation& other);
  Segmentation& operator=(const Segmentation& other);
  Segmentation(Segmentation&&) = default;
  Segmentation& operator=(Segmentation&&) = default;

  const ImageGeometry& geometry() const { return geometry_; }

  int layerCount() const { return static_cast<int>(layers_.size()); }
  // Each layer is a uint8 label volume on geometry().
  const Volume& layer(int index) const { return *layers_.at(index); }
  Volume& layer(int index) { return *layers_.at(index); }
  std::shared_ptr<Volume> layerPtr(int index) { return layers_.at(index); }
  std::shared_ptr<const Volume> layerPtr(int index) const { return layers_.at(index); }
  // Adds a zero layer, or the given volume (uint8 on geometry(), else std::invalid_argument).
  void addLayer();
  void addLayer(std::shared_ptr<Volume> layer);
  // Replaces layer `index` by `layer` (uint8 on geometry(), else std::invalid_argument).
  void setLayer(int index, std::shared_ptr<Volume> layer);

  std::vector<Segment>& segments() { return segments_; }
  const std::vector<Segment>& segments() const { return segments_; }
  // Index into segments() of the segment with this layer/label, or -1.
  int findSegment(int layer, int labelValue) const;

  // Voxels carrying each segment's label, in segments() order.
  std::vector<std::size_t> voxelCounts() const;

 private:
  ImageGeometry geometry_;
  void checkLayer(const std::shared_ptr<Volume>& layer) const;
  std::vector<std::shared_ptr<Volume>> layers_;
  std::vector<Segment> segments_;
};

}  // namespace fivrs
