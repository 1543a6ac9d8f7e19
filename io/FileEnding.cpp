#include "FileEnding.h"

#include <cctype>
#include <filesystem>

namespace fivrs {

std::string knownFileEnding(const std::string& path) {
  std::string name = std::filesystem::path(path).filename().string();
  for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const std::string ext : {".seg.nrrd", ".nii.gz", ".nrrd", ".nhdr", ".nii", ".yaml", ".yml", ".dcm"})
    if (name.size() >= ext.size() && name.compare(name.size() - ext.size(), std::string::npos, ext) == 0) return ext;
  return "";
}

}  // namespace fivrs
