#pragma once
// One segment table for all atlases. The same structure carries different label values (and
// sometimes no name) in different atlases: segments are matched by name (case-insensitive), and
// a segment whose name a reader made up from its colour ("Segment_fff9db": a FIVRS stack read
// without its labels.json) is matched by colour, taking the other atlas's real name. Each atlas
// is then one label map in the unified values 1..254 (255 is kept for "undecided" in fusion).
#include <string>
#include <vector>

#include "core/Segmentation.h"

namespace fivrs::autoseg {

class LabelTable {
 public:
  // Adds an atlas's segments; returns its lookup (original layer, label) -> unified label.
  // Throws AutosegError when the atlas has no segment or the table would pass 254 entries.
  void add(const std::string& atlasName, const Segmentation& labels);

  // The unified segments: label value = index + 1, layer 0; name, colour, critical flag,
  // material and hardness from the first atlas that had the structure.
  const std::vector<Segment>& segments() const { return segments_; }

  // Atlas `index` (in add() order) flattened to one uint8 map of unified labels on its own grid
  // (where segments of several layers overlap, the later layer wins).
  // Throws AutosegError when no voxel carries a label.
  Volume unifiedLabels(std::size_t atlasIndex, const std::string& atlasName, const Segmentation& labels) const;

  // A name the reader generated from the colour, not one a person gave.
  static bool isColourName(const std::string& name);

 private:
  int match(const Segment& s) const;
  std::vector<Segment> segments_;
  // Per atlas: for each layer, 256 entries original label -> unified label (0 = none).
  std::vector<std::vector<std::vector<uint8_t>>> maps_;
};

}  // namespace fivrs::autoseg
