#pragma once
// Label layers on a volume's grid and the segment table that names their values. Several layers
// exist only where segments overlap (3D Slicer's 4D seg.nrrd); most segmentations have one.
#include <cstdint>
#include <vector>

#include "Segment.h"
#include "Volume.h"

namespace fivrs {

class Segmentation {
 public:
  Segmentation() = default;
  explicit Segmentation(const ImageGeometry& geometry, int layerCount = 1);

  const ImageGeometry& geometry() const { return geometry_; }

  int layerCount() const { return static_cast<int>(layers_.size()); }
  // Each layer is a uint8 label volume on geometry().
  const Volume& layer(int index) const { return layers_.at(index); }
  Volume& layer(int index) { return layers_.at(index); }
  void addLayer();

  std::vector<Segment>& segments() { return segments_; }
  const std::vector<Segment>& segments() const { return segments_; }
  // Index into segments() of the segment with this layer/label, or -1.
  int findSegment(int layer, int labelValue) const;

  // Voxels carrying each segment's label, in segments() order.
  std::vector<std::size_t> voxelCounts() const;

 private:
  ImageGeometry geometry_;
  std::vector<Volume> layers_;
  std::vector<Segment> segments_;
};

}  // namespace fivrs
