#pragma once
// A segmentation file (a seg.nrrd, or anything the loader reads with segments) written as a DICOM
// SEG of the DICOM series it was made on: what `fivrs-cli pacs store FILE.seg.nrrd --reference
// DICOM` sends. Slicer's terminology tags in a seg.nrrd become the segments' DICOM codes.
#include <string>

namespace fivrs {

// False with *error (naming the file and what is wrong) when the segmentation cannot be loaded,
// has no segments, or is not on the grid of a series in `referenceDicom`.
bool exportDicomSeg(const std::string& segmentationPath, const std::string& referenceDicom, const std::string& outPath,
                    std::string* error);

}  // namespace fivrs
