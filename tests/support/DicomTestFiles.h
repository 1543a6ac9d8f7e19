#pragma once
// What the PACS tests share about the DICOM files they send and get back: the files under a
// folder (recursive, sorted), and the voxels a folder loads to (sha256 of the first volume).
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "io/DataSource.h"
#include "io/Sha256.h"

namespace fivrs::test {

inline std::vector<std::string> filesUnder(const std::string& folder) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(folder))
    if (e.is_regular_file()) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

inline std::string voxelHash(const std::string& path) {
  const LoadResult r = loadDataSource(path);
  if (!r.ok() || r.datasets.empty()) return "load failed: " + r.error;
  const auto& bytes = r.datasets.front()->image->bytes();
  return sha256Hex(bytes.data(), bytes.size());
}

}  // namespace fivrs::test
