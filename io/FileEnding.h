#pragma once
// Which data format a path's ending names, case-insensitively, longest ending first (so
// "x.seg.nrrd" is a segmentation, not a plain NRRD). Readers and writers pick their storage class
// from it, so both sides agree on what an ending means.
#include <string>

namespace fivrs {

// One of ".seg.nrrd", ".nii.gz", ".nrrd", ".nhdr", ".nii", ".yaml", ".yml", ".dcm"; "" otherwise.
std::string knownFileEnding(const std::string& path);

}  // namespace fivrs
