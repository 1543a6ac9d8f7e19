#pragma once
// Opens a .nrrd/.nhdr (or a 3D Slicer .seg.nrrd) as a Dataset.
//
// Plain files: format "nrrd", one Dataset whose image is the array as stored (type kept, e.g.
// int32 CT stays int32), in LPS. 1-D and 2-D files become volumes with dims padded with 1.
// Segmentations (Segment0_* or Segmentation_* fields): format "seg.nrrd", modality "SEG";
// `segmentation` holds every label layer (uint8) and the segment table; `image` is layer 0's
// labels as stored in the file (the file's type for a 3-D file, uint8 for a 4-D layered file),
// so `info`'s data_sha256 describes the first layer.
// Everything that cannot be loaded gives LoadResult::error "<path>: <what>, <what to do>".
#include <string>

#include "io/common/LoadResult.h"

namespace fivrs {

LoadResult readNrrd(const std::string& path);

}  // namespace fivrs
