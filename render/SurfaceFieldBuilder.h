#pragma once
// CPU side of the 3D view: packs a Dataset into the 4 x uint8 volume the ray caster samples, and
// keeps it current box by box while voxels change (drilling), so that only the changed box has to
// go to the GPU.
//
// Channels per voxel (RGBA8 texture):
//   0 Field      surface field, 0..255. Labels: occupancy x (label has a segment); the iso-surface
//                at 127.5 under linear interpolation is the anatomy's surface, and fractional
//                occupancy moves it smoothly, so drilled cut surfaces come out smooth.
//                Occupancy source (DVR): occupancy alone, which fades removed CT voxels out.
//   1 Smoothed   Field blurred with the N-wide box filter of the FIVRS N^3 normal: central
//                differences of it equal the mean of N^3 central differences of Field (both are
//                linear and shift-invariant), at the cost of one gradient per pixel.
//   2 Label      the segment drawn there, as its render index (renderIndex: its place in the
//                segment list + 1; 0: none), read without interpolation in the shader. Every
//                label layer counts: where segments of several layers overlap, the highest
//                layer's is drawn (in Slicer's files the later layers hold the segments that
//                overlap those before)
//   3 Intensity  the image packed into 8 bits over [intensityLo, intensityHi] (CT for DVR), or 0
//                when the data set has no image of its own (label-only files)
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/Dataset.h"

namespace fivrs {

class SurfaceFieldBuilder {
 public:
  static constexpr int kComponents = 4;
  enum Channel { kField = 0, kSmoothed = 1, kLabel = 2, kIntensity = 3 };
  enum class FieldSource { Labels, Occupancy };

  struct Options {
    FieldSource source = FieldSource::Labels;
    int smoothingN = 0;                    // 0 or 1: Smoothed = Field; 2..5: N-wide blur
    std::array<bool, 256> labelInField{};  // render indices that form the surface
    bool operator==(const Options& o) const {
      return source == o.source && smoothingN == o.smoothingN && labelInField == o.labelInField;
    }
  };

  // The render index of segment number `segmentIndex` of the segment list (0: not drawn, past
  // the 255 an 8-bit channel holds).
  static int renderIndex(std::size_t segmentIndex) { return segmentIndex < 255 ? int(segmentIndex) + 1 : 0; }
  // Render indices that have a segment (visible or not: visibility is the shader's business).
  static std::array<bool, 256> segmentLabels(const Dataset& dataset);
  // Whether the image is an intensity volume of its own, not a copy of the label map (ADF files).
  static bool hasIntensityImage(const Dataset& dataset);
  // Half-width of the Smoothed filter for N: the blur of a box reads this far around it.
  static int smoothingRadius(int n) { return n <= 1 ? 0 : n / 2; }

  // Packs the whole data set. Null, or a data set without voxels, leaves an empty buffer.
  void build(std::shared_ptr<const Dataset> dataset, const Options& options);
  void clear();
  // New options for the same data set: returns the box of texels that changed (empty if none).
  VoxelBox setOptions(const Options& options);
  // Re-reads labels, occupancy and image inside `changed` (clamped to the grid) and re-blurs
  // around it; returns the box of texels that changed, i.e. `changed` grown by the filter radius.
  VoxelBox update(const VoxelBox& changed);

  bool empty() const { return data_.empty(); }
  const Options& options() const { return options_; }
  const std::shared_ptr<const Dataset>& dataset() const { return dataset_; }
  Index3 dims() const { return dims_; }
  VoxelBox wholeBox() const { return {{0, 0, 0}, {dims_[0] - 1, dims_[1] - 1, dims_[2] - 1}}; }
  const std::vector<uint8_t>& data() const { return data_; }
  uint8_t* mutableData() { return data_.data(); }
  uint8_t at(int i, int j, int k, Channel c) const {
    return data_[(static_cast<std::size_t>(k) * dims_[1] * dims_[0] + static_cast<std::size_t>(j) * dims_[0] + i) * kComponents + c];
  }

  bool hasIntensity() const { return hasIntensity_; }
  // Image values that map to 0 and 255 in the Intensity channel.
  double intensityLo() const { return lo_; }
  double intensityHi() const { return hi_; }

 private:
  void packFields(const VoxelBox& box);  // Field, Label, Intensity
  void blur(const VoxelBox& out);        // Smoothed over `out`, reading Field around it
  VoxelBox clampToGrid(const VoxelBox& b) const;
  VoxelBox grow(const VoxelBox& b, int r) const;

  std::shared_ptr<const Dataset> dataset_;
  Options options_;
  Index3 dims_{0, 0, 0};
  std::vector<uint8_t> data_;
  bool hasIntensity_ = false;
  double lo_ = 0.0, hi_ = 1.0;
};

}  // namespace fivrs
