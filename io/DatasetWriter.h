#pragma once
// Writes a data set in the format its output path names (INTERFACES.md `convert`): .nrrd (the
// image), .seg.nrrd (the segmentation, 3D Slicer compatible), .nii/.nii.gz (the image), .yaml
// (ADF + PNG stack for the FIVRS/AMBF simulator). The GUI's save actions use the same code.
#include <string>

#include "core/Dataset.h"

namespace fivrs {

// False with *error = "<what is wrong>, <which file>, <what to do>".
bool writeDataset(const Dataset& dataset, const std::string& outPath, std::string* error);

// The output kinds writeDataset knows, for messages: ".nrrd, .seg.nrrd, .nii.gz, .yaml".
const char* writableExtensions();

}  // namespace fivrs
