#include "DataSource.h"

#include <filesystem>

#include "DemoTemporalBone.h"
#include "FileEnding.h"
#include "adf/AdfStorage.h"
#include "nifti/NiftiStorage.h"
#include "nrrd/NrrdReader.h"
#include "dicom/DicomReader.h"

namespace fivrs {

LoadResult loadDataSource(const std::string& path, const LoadOptions& options) {
  LoadResult r;
  r.path = path;
  if (isDemoUri(path)) {
    r.format = "demo";
    DemoOptions demo;
    std::string why;
    if (!parseDemoUri(path, &demo, &why)) {
      r.error = why;
      return r;
    }
    r.datasets.push_back(makeDemoTemporalBone(demo));
    return r;
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    r.error = "cannot open '" + path + "': no such file or folder; check the path";
    return r;
  }
  const std::string ext = knownFileEnding(path);
  if (ext == ".yaml" || ext == ".yml") return readAdf(path);
  if (ext == ".nii" || ext == ".nii.gz") return readNifti(path);
  if (ext == ".nrrd" || ext == ".nhdr" || ext == ".seg.nrrd") return readNrrd(path);
  // Folders, DICOMDIRs and DICOM files (with or without the .dcm ending or a preamble).
  if (looksLikeDicom(path)) return readDicom(path, options);
  r.error = "cannot read '" + path + "': not a format the workstation knows (DICOM, .nrrd, .nhdr, .seg.nrrd, "
            ".nii, .nii.gz, ADF .yaml); check the file, or convert it to NRRD or NIfTI";
  return r;
}

}  // namespace fivrs
