#pragma once
// Puts a segmentation onto a reference volume's grid, as 3D Slicer does when a segmentation is
// shown over the scan it was made on: the same grid is taken as is; a different one (cropped
// extent, other spacing or orientation) is resampled with nearest-neighbour lookup, so labels
// never blend, and the caller is told with a warning.
#include <memory>
#include <string>

#include "Dataset.h"

namespace fivrs {

struct ResampleResult {
  std::shared_ptr<Segmentation> segmentation;  // on the reference grid
  bool resampled = false;                      // grids differed
};

ResampleResult resampleSegmentationOnto(const Segmentation& source, const ImageGeometry& reference);

// Gives `reference` the segmentation of `segmentationSource` (a seg.nrrd or label data set),
// resampled when needed; adds a "resampled" warning to the reference when it was. False with
// *error when the source has no segmentation or the two do not overlap at all.
bool attachSegmentation(Dataset& reference, const Dataset& segmentationSource, std::string* error);

}  // namespace fivrs
