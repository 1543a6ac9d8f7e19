#pragma once
// Which axes of a NRRD array are space (at most three, padded to a 3-D grid) and which one, if
// any, is a list of components (the layers of a 4-D 3D Slicer segmentation), and the grid in
// patient LPS millimetres converted from the file's space.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "NrrdHeader.h"
#include "core/Dataset.h"
#include "core/ImageGeometry.h"

namespace fivrs {

struct NrrdLayout {
  std::vector<int> spatialAxes;  // file axis of grid axis i, j, k (fewer when the file is 1-D/2-D)
  int listAxis = -1;             // the one non-spatial axis with more than one sample, or -1
  std::uint64_t listSize = 1;
  // Elements before and after the list axis in file order: element (outer, list, inner) is at
  // (outer * listSize + list) * innerCount + inner.
  std::uint64_t innerCount = 1;
  std::uint64_t outerCount = 1;
  std::uint64_t elementCount = 0;  // all elements the file holds (product of sizes)
  ImageGeometry geometry;          // LPS, dims padded with 1
  std::vector<Warning> warnings;   // no-geometry, oblique
};

// Fails (with the reason and what to do in `why`) for more than three spatial axes, more than
// one non-spatial axis with several samples, or a grid too large for int indices.
bool computeNrrdLayout(const NrrdInfo& info, NrrdLayout* layout, std::string* why);

// The NRRD space of written files is LPS, so writers only need the vectors back:
// column c of the direction scaled by spacing c.
std::vector<std::array<double, 3>> spaceDirectionsOf(const ImageGeometry& g);

}  // namespace fivrs
