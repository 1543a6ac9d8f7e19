#pragma once
// What multi-atlas segmentation takes and gives, on the core types only (ITK stays inside
// autoseg/'s .cpp files): the atlases, the options, the fused result with a confidence per
// structure, and the one error type every bad input becomes.
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/Segmentation.h"

namespace fivrs::autoseg {

// A bad input or a registration that cannot succeed: what is wrong, which input, what to do.
class AutosegError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Side { Left, Right, Unknown };
const char* sideName(Side side);  // "left", "right", "unknown"

// One labelled case. Its intensity image is synthesized from the segment names (the atlases of
// FIVRS are label stacks without their CT): SyntheticIntensity.h.
struct Atlas {
  std::string name;  // what messages call it (the file name)
  std::shared_ptr<const Segmentation> labels;
};

struct Options {
  // Given by the user (--side); else found from the result's anatomy (SideFinder.h).
  std::optional<Side> side;
  // Search the 48 axis permutations and flips for the initial alignment (index orientations of
  // scans and PNG stacks differ). Off: the atlas is taken where its geometry puts it (an atlas
  // already in the target's space), and one that does not overlap the target is an error.
  bool searchOrientation = true;
  // Deformable stage (diffeomorphic demons); off leaves rigid + affine.
  bool deformable = true;
  // Called with one line per stage ("atlas 1/2 LT143: affine ... 12.3 s").
  std::function<void(const std::string&)> log;
};

struct StructureResult {
  std::string name;
  std::size_t voxels = 0;
  // Mean fraction of the atlases that voted for the structure over its fused voxels: 1 where all
  // atlases agree everywhere, 1/N where each voxel had one vote. With one atlas it is always 1
  // (no second opinion): read it as agreement, not as accuracy.
  double confidence = 0;
};

struct AtlasReport {
  std::string name;
  bool mirrored = false;      // the best initial orientation was a mirror (an atlas of the other side)
  std::string orientation;    // the axis permutation picked, e.g. "-y +x +z"
  double correlation = 0;     // normalised cross-correlation with the target after registration
  double seconds = 0;
};

struct Result {
  Segmentation segmentation;  // on the target's grid, one layer, the atlases' segment table
  Side side = Side::Unknown;
  std::vector<StructureResult> structures;  // in segmentation.segments() order
  std::vector<AtlasReport> atlases;
  double seconds = 0;
};

}  // namespace fivrs::autoseg
