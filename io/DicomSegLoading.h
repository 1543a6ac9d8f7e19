#pragma once
// DICOM as the loader reads it: image series (io/dicom) with the DICOM SEG objects found beside
// them (io/dicomseg) attached as the segmentations of the series they reference. A SEG named on
// its own loads as a segmentation on the grid its frames span.
#include <string>

#include "io/common/LoadResult.h"

namespace fivrs {

// Whether `path` is one DICOM SEG file (reads only its first attributes).
bool isDicomSegPath(const std::string& path);

// The "dicom" format's reader. A SEG whose referenced series is not there loads as its own
// data set; one on another grid than its series is resampled onto it (with a warning).
LoadResult readDicomWithSegmentations(const std::string& path, const LoadOptions& options);

}  // namespace fivrs
