#include "DatasetWriter.h"

#include "adf/AdfStorage.h"
#include "nifti/NiftiStorage.h"
#include "nrrd/NrrdWriter.h"

namespace fivrs {

namespace {
bool endsWith(const std::string& s, const std::string& end) {
  if (s.size() < end.size()) return false;
  for (std::size_t i = 0; i < end.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - end.size() + i])) != end[i]) return false;
  return true;
}
}  // namespace

const char* writableExtensions() { return ".nrrd, .seg.nrrd, .nii, .nii.gz, .yaml"; }

bool writeDataset(const Dataset& d, const std::string& out, std::string* error) {
  auto needSegments = [&](const char* what) {
    if (d.segmentation) return true;
    if (error) *error = "'" + d.name + "' has no segmentation to write as " + what + " (" + out + "); write .nrrd or .nii.gz instead";
    return false;
  };
  if (endsWith(out, ".seg.nrrd")) return needSegments(".seg.nrrd") && writeSegNrrd(d, out, error);
  if (endsWith(out, ".nrrd")) return writeNrrd(*d.image, out, error);
  if (endsWith(out, ".nii") || endsWith(out, ".nii.gz")) return writeNifti(*d.image, out, error);
  if (endsWith(out, ".yaml") || endsWith(out, ".yml")) return needSegments(".yaml (FIVRS PNG stack)") && writeAdf(d, out, error);
  if (error) *error = "cannot tell the output format of '" + out + "'; end it with one of " + writableExtensions();
  return false;
}

}  // namespace fivrs
