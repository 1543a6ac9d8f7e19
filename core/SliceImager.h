#pragma once
// Turns one slice of a data set into display pixels: window/level of the intensities, then the
// label overlay (fill and outline). No widgets: slice views paint what this makes, tests check it.
#include <cstdint>
#include <vector>

#include "Dataset.h"
#include "SliceDisplaySettings.h"

namespace fivrs {

enum class SliceOrientation { Axial, Coronal, Sagittal };
const char* orientationName(SliceOrientation o);

// How a view orientation maps onto a volume's index axes. Radiological convention as in 3D
// Slicer: axial and coronal show the patient's right on the screen's left, superior and anterior
// up; sagittal shows anterior on the left. Each screen axis takes the index axis closest to it,
// so slightly oblique volumes show in their own grid, never resampled.
struct SliceAxes {
  int horizontal = 0, vertical = 1, normal = 2;  // index axes
  bool flipHorizontal = false;  // index decreases rightwards
  bool flipVertical = false;    // index decreases downwards
  // Which end of the normal axis points towards the viewer-independent "+" direction
  // (superior, posterior, left): the slider increases in that direction.
  bool flipNormal = false;

  static SliceAxes forOrientation(SliceOrientation o, const ImageGeometry& g);

  int width(const ImageGeometry& g) const { return g.dims[horizontal]; }
  int height(const ImageGeometry& g) const { return g.dims[vertical]; }
  int sliceCount(const ImageGeometry& g) const { return g.dims[normal]; }

  Index3 voxelAt(const ImageGeometry& g, int x, int y, int slice) const;
  // Pixel column/row of a voxel index (inverse of voxelAt), and the slice it lies in.
  void pixelOf(const ImageGeometry& g, const Index3& ijk, int* x, int* y, int* slice) const;
};

struct SliceImage {
  int width = 0, height = 0;
  double pixelWidthMm = 1.0, pixelHeightMm = 1.0;  // physical size of a pixel, for aspect
  std::vector<uint32_t> argb;                      // 0xAARRGGBB, row-major, top row first
  uint32_t pixel(int x, int y) const { return argb[static_cast<std::size_t>(y) * width + x]; }
};

class SliceImager {
 public:
  static SliceImage render(const Dataset& dataset, const SliceAxes& axes, int slice,
                           const SliceDisplaySettings& display);
};

}  // namespace fivrs
