#pragma once
// Writes volumes as gzip NRRD in LPS with "space directions", and segmentations as 3D Slicer
// compatible .seg.nrrd (vtkMRMLSegmentationStorageNode's layout: uint8, 3-D for one layer, 4-D
// "list domain domain domain" for several, Segment*/Segmentation_* fields in Slicer's order).
// Files are written to "<path>.partial" and renamed, so a failed write never leaves half a file.
#include <string>

#include "SegNrrdStorage.h"
#include "core/Dataset.h"
#include "core/Volume.h"

namespace fivrs {

bool writeNrrd(const Volume& volume, const std::string& path, std::string* error);

// Writes dataset.segmentation (with the metadata kept from the file it was read from, if any).
// A dataset without a segmentation is written as a labelmap when its image holds whole numbers
// 0..255 (one segment per label, as Slicer imports labelmaps); otherwise it is an error.
bool writeSegNrrd(const Dataset& dataset, const std::string& path, std::string* error);
bool writeSegNrrd(const Segmentation& segmentation, const SegNrrdMetadata& metadata, const std::string& path,
                  std::string* error);

}  // namespace fivrs
