#pragma once
// NIfTI-1 (.nii, .nii.gz) through ITK's NIfTI ImageIO. ITK reports geometry in LPS (it converts
// the qform/sform from NIfTI's RAS), which is what the rest of the workstation uses.
#include <string>

#include "io/common/LoadResult.h"

namespace fivrs {

bool isNiftiPath(const std::string& path);
LoadResult readNifti(const std::string& path);
bool writeNifti(const Volume& volume, const std::string& path, std::string* error);

}  // namespace fivrs
