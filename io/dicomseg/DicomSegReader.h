#pragma once
// Reads a DICOM SEG file into a segmentation: segments with their names and colours, each
// frame's mask placed on the slice its plane position names. The grid is the referenced series'
// when the caller has it and every frame lies on it; otherwise it is rebuilt from the frames'
// positions with the series loader's slice geometry. Segments that overlap go on separate label
// layers, as 3D Slicer stores them; segments that do not share one.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/Dataset.h"
#include "core/Segmentation.h"

namespace fivrs::dicomseg {

struct SegReadResult {
  std::shared_ptr<Segmentation> segmentation;  // null with error set
  std::string seriesUid, studyUid, frameOfReferenceUid, seriesDescription;
  std::vector<std::string> referencedSeriesUids;
  bool onReferenceGrid = false;  // placed on the grid the caller gave
  // Slicer `Tags` per Segment::id of the segmentation, from the segments' DICOM codes.
  std::map<std::string, std::string> slicerTags;
  std::vector<Warning> warnings;
  std::string error;
};

// `referenceGrid` (may be null): the grid of the series the SEG refers to.
SegReadResult readDicomSeg(const std::string& path, const ImageGeometry* referenceGrid = nullptr);

}  // namespace fivrs::dicomseg
