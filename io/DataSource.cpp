#include "DataSource.h"

#include <filesystem>

#include "DemoTemporalBone.h"
#include "adf/AdfStorage.h"
#include "nifti/NiftiStorage.h"

namespace fivrs {

namespace {
std::string lowerExtension(const std::string& path) {
  std::string name = std::filesystem::path(path).filename().string();
  for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* ext : {".seg.nrrd", ".nii.gz", ".nrrd", ".nhdr", ".nii", ".yaml", ".yml", ".dcm"})
    if (name.size() >= std::char_traits<char>::length(ext) &&
        name.compare(name.size() - std::char_traits<char>::length(ext), std::string::npos, ext) == 0)
      return ext;
  return "";
}
}  // namespace

LoadResult loadDataSource(const std::string& path, const LoadOptions& /*options*/) {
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
  const std::string ext = lowerExtension(path);
  if (ext == ".yaml" || ext == ".yml") return readAdf(path);
  if (ext == ".nii" || ext == ".nii.gz") return readNifti(path);
  // Scan import (DICOM, NRRD, seg.nrrd, NIfTI, ADF PNG stacks) is its own piece of work; until
  // it lands, say so plainly instead of guessing at the bytes.
  r.error = "cannot read '" + path + "'" + (ext.empty() ? std::string() : " (" + ext + ")") +
            ": this build reads only the built-in demo anatomy; open demo:temporal-bone, or use a "
            "build with scan import";
  return r;
}

}  // namespace fivrs
