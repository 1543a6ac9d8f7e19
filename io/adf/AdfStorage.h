#pragma once
// FIVRS / AMBF volumes: an ADF YAML file describing a stack of RGBA PNG (or JPG) slices, one
// colour per anatomical structure, with the volume's physical size in metres.
//
// Reading: slices are `<path>/<prefix><index>.<format>` with an UNPADDED index from 0. `count` is
// an upper bound, as the simulator treats it (ear3_171 says 512 and ships 169 slices): slices
// are read from 0 until the first missing index. Names, label values and materials come from a
// colour table (labels.json) in the YAML's folder or its parent, else from the built-in FIVRS
// anatomy colour table (RT138 and LT143 ship without one); PNG artefact colours join the entry
// they copy and colours no entry explains are dropped with a warning (StackColors.h). ADF has no
// patient frame: the axes are taken as L, P, S with the origin at the first voxel, and the volume
// carries a `no-geometry` warning saying so.
//
// Writing: the PNG stack, the YAML and a labels.json with names, colours, label values and each
// segment's material, hardness and critical flag, so the simulator can load the anatomy and this
// reader gets them back.
#include <array>
#include <string>

#include "io/common/LoadResult.h"

namespace fivrs {

// What an ADF YAML says about its first volume (the first name in `volumes:`).
struct AdfVolumeInfo {
  std::string name;
  std::string imageDir;  // the images' folder, `path:` resolved against the YAML's folder
  std::string prefix, format;
  int count = 0;  // an upper bound on the slices (see above)
  std::array<double, 3> dimensionsM{0, 0, 0};  // physical size in metres, each in (0, 10]
};

// Parses ADF YAML text; `baseDir` is the folder relative image paths start from. False with
// *error saying which key is missing or wrong (no path prefix). Never throws.
bool parseAdfText(const std::string& yaml, const std::string& baseDir, AdfVolumeInfo* out, std::string* error);

bool isAdfYaml(const std::string& path);
LoadResult readAdf(const std::string& yamlPath);
bool writeAdf(const Dataset& dataset, const std::string& yamlPath, std::string* error);

}  // namespace fivrs
