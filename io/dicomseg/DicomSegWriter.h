#pragma once
// Writes a segmentation as one binary DICOM Segmentation object (DCMTK's dcmseg) of the DICOM
// series it was made on: same patient, study and frame of reference, a new series, one segment
// per structure (label = name, CIELab display colour from the RGB colour, algorithm MANUAL,
// category/type codes from Slicer's terminology tags or the generic "Tissue"), and one frame per
// segment and slice that holds any of its voxels (as dcmqi writes them: empty frames are left
// out). Each frame names its plane position and the source image it was drawn on.
#include <map>
#include <string>

#include "core/Segmentation.h"

namespace fivrs::dicomseg {

struct SegWriteOptions {
  std::string seriesDescription = "Segmentation";
  // Slicer's SegmentN_Tags field per Segment::id, where the segmentation came from a seg.nrrd;
  // segments without one get the generic terms.
  std::map<std::string, std::string> slicerTags;
};

// `referencePath`: a DICOM file or folder holding the series whose grid the segmentation is on
// (a folder may hold other series: the one on the segmentation's grid is used). False with
// *error (naming the file and what is wrong) when the grids differ, the series cannot be read,
// or the object cannot be written.
bool writeDicomSeg(const Segmentation& segmentation, const std::string& referencePath, const std::string& outPath,
                   const SegWriteOptions& options, std::string* error);

}  // namespace fivrs::dicomseg
