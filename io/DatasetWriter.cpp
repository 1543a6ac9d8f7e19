#include "DatasetWriter.h"

#include "FileEnding.h"
#include "adf/AdfStorage.h"
#include "nifti/NiftiStorage.h"
#include "nrrd/NrrdWriter.h"

namespace fivrs {

const char* writableExtensions() { return ".nrrd, .seg.nrrd, .nii, .nii.gz, .yaml"; }

bool writeDataset(const Dataset& d, const std::string& out, std::string* error) {
  auto needSegments = [&](const char* what) {
    if (d.segmentation) return true;
    if (error) *error = "'" + d.name + "' has no segmentation to write as " + what + " (" + out + "); write .nrrd or .nii.gz instead";
    return false;
  };
  const std::string ending = knownFileEnding(out);
  if (ending == ".seg.nrrd") return needSegments(".seg.nrrd") && writeSegNrrd(d, out, error);
  if (ending == ".nrrd") return writeNrrd(*d.image, out, error);
  if (ending == ".nii" || ending == ".nii.gz") return writeNifti(*d.image, out, error);
  if (ending == ".yaml" || ending == ".yml") return needSegments(".yaml (FIVRS PNG stack)") && writeAdf(d, out, error);
  if (error) *error = "cannot tell the output format of '" + out + "'; end it with one of " + writableExtensions();
  return false;
}

}  // namespace fivrs
