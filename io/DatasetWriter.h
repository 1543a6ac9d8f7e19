#pragma once
// Writes a data set in the format its output path names (INTERFACES.md `convert`): .nrrd (the
// image), .seg.nrrd (the segmentation, 3D Slicer compatible), .nii/.nii.gz (the image), .yaml
// (ADF + PNG stack for the FIVRS/AMBF simulator). The GUI's save actions use the same code; the
// endings and their writers are FileFormats.h's registry.
#include <string>

#include "core/Dataset.h"

namespace fivrs {

// False with *error = "<what is wrong>, <which file>, <what to do>".
bool writeDataset(const Dataset& dataset, const std::string& outPath, std::string* error);

}  // namespace fivrs
