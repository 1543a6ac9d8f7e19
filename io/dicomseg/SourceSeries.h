#pragma once
// The DICOM series a segmentation was made on, as a SEG needs it: the voxel grid the loader gives
// that series, and for each slice of the grid the image it came from (SOP class and instance,
// frame, position). Headers only: no pixels are decoded. Uses the same grouping and slice
// geometry as the series loader (io/dicom), so the grid is exactly the one `info` reports.
#include <string>
#include <vector>

#include "core/ImageGeometry.h"

namespace fivrs::dicomseg {

struct SourceSlice {
  bool present = false;  // false: a slice the loader fills in (missing from the series)
  std::string file, sopClassUid, sopInstanceUid;
  int frame = 0;          // 0-based frame inside a multi-frame file
  int framesInFile = 1;
  Vec3 position{0, 0, 0};  // the image's own ImagePositionPatient
};

struct SourceSeries {
  std::string seriesUid, studyUid, frameOfReferenceUid;
  std::string firstFile;  // patient, study and frame of reference are copied from it
  ImageGeometry grid;
  std::vector<SourceSlice> slices;  // one per grid slice (grid.dims[2])
};

// Every image volume `path` (a file or folder) holds, as the loader would split them. False with
// *error naming the path when nothing there is an image series.
bool readSourceSeries(const std::string& path, std::vector<SourceSeries>* series, std::string* error);

// The one of `candidates` whose grid is `grid` (dims, spacing, origin, direction within
// tolerance), or failing that one whose voxel lattice holds `grid` as a part (3D Slicer saves a
// seg.nrrd cropped to its segments' extent): then *cropped is set. Null with *error saying how
// each differs.
const SourceSeries* pickSeriesOnGrid(const std::vector<SourceSeries>& candidates, const ImageGeometry& grid,
                                     const std::string& path, bool* cropped, std::string* error);

}  // namespace fivrs::dicomseg
