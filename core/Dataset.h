#pragma once
// One loaded data set: an image volume, optionally a segmentation on its grid, and what the
// reader noticed about it (warnings with INTERFACES.md codes).
#include <memory>
#include <string>
#include <vector>

#include "Segmentation.h"
#include "Volume.h"

namespace fivrs {

struct Warning {
  std::string code;     // INTERFACES.md code: irregular-spacing, oblique, rescaled...
  std::string message;  // what a user reads
};

struct Dataset {
  std::string id;           // series instance UID, file name or demo name
  std::string name;         // short display name
  std::string description;
  std::string modality;     // CT, MR, SEG...
  std::string sourcePath;   // what the user opened
  std::string format;       // dicom, nrrd, seg.nrrd, nifti, adf-png, demo
  std::shared_ptr<Volume> image;                // always present
  std::shared_ptr<Segmentation> segmentation;   // may be null
  // Material left per voxel for drilling, uint8 on the image grid: 255 untouched, 0 removed,
  // fractions in between so cut surfaces stay smooth. Null until something is removed.
  std::shared_ptr<Volume> occupancy;
  std::vector<Warning> warnings;

  const ImageGeometry& geometry() const { return image->geometry(); }
  bool hasSegments() const { return segmentation && !segmentation->segments().empty(); }
};

}  // namespace fivrs
