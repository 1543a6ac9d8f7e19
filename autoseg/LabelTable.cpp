#include "LabelTable.h"

#include <cctype>
#include <cmath>

#include "AutosegTypes.h"

namespace fivrs::autoseg {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// PNG stacks hold near-duplicate colours (alpha-254 coalescing artefacts a few units off).
bool sameColour(const Color& a, const Color& b) {
  const double tol = 12.0 / 255.0;
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

}  // namespace

bool LabelTable::isColourName(const std::string& name) {
  if (name.size() != 14 || name.compare(0, 8, "Segment_") != 0) return false;
  for (std::size_t i = 8; i < name.size(); ++i)
    if (!std::isxdigit(static_cast<unsigned char>(name[i]))) return false;
  return true;
}

int LabelTable::match(const Segment& s) const {
  const std::string name = lower(s.name);
  for (std::size_t i = 0; i < segments_.size(); ++i)
    if (lower(segments_[i].name) == name) return static_cast<int>(i);
  // By colour only where one of the two names is made up: two named structures of one colour
  // stay apart.
  for (std::size_t i = 0; i < segments_.size(); ++i)
    if ((isColourName(s.name) || isColourName(segments_[i].name)) && sameColour(segments_[i].color, s.color))
      return static_cast<int>(i);
  return -1;
}

void LabelTable::add(const std::string& atlasName, const Segmentation& labels) {
  if (labels.segments().empty())
    throw AutosegError("atlas '" + atlasName + "' has no segments: an atlas must be a labelled case (seg.nrrd or ADF stack)");
  std::vector<std::vector<uint8_t>> map(static_cast<std::size_t>(labels.layerCount()), std::vector<uint8_t>(256, 0));
  for (const Segment& s : labels.segments()) {
    if (s.layer < 0 || s.layer >= labels.layerCount() || s.labelValue <= 0 || s.labelValue > 255) continue;
    int u = match(s);
    if (u < 0) {
      if (segments_.size() >= 254)
        throw AutosegError("the atlases hold more than 254 different structures together; use fewer atlases");
      Segment copy = s;
      copy.layer = 0;
      copy.labelValue = static_cast<int>(segments_.size()) + 1;
      copy.id = "Segment_" + std::to_string(copy.labelValue);
      segments_.push_back(copy);
      u = static_cast<int>(segments_.size()) - 1;
    } else if (isColourName(segments_[u].name) && !isColourName(s.name)) {
      // A real name (and what goes with it) replaces the colour-made one.
      const int value = segments_[u].labelValue;
      const std::string id = segments_[u].id;
      segments_[u] = s;
      segments_[u].layer = 0;
      segments_[u].labelValue = value;
      segments_[u].id = id;
    }
    map[static_cast<std::size_t>(s.layer)][static_cast<std::size_t>(s.labelValue)] = static_cast<uint8_t>(u + 1);
  }
  maps_.push_back(std::move(map));
}

Volume LabelTable::unifiedLabels(std::size_t atlasIndex, const std::string& atlasName, const Segmentation& labels) const {
  const auto& map = maps_.at(atlasIndex);
  Volume out(labels.geometry(), ScalarType::UInt8);
  uint8_t* dst = out.data<uint8_t>();
  bool any = false;
  for (int l = 0; l < labels.layerCount() && l < static_cast<int>(map.size()); ++l) {
    const uint8_t* src = labels.layer(l).data<uint8_t>();
    const auto& m = map[static_cast<std::size_t>(l)];
    for (std::size_t n = 0; n < out.voxelCount(); ++n)
      if (src[n] != 0 && m[src[n]] != 0) {
        dst[n] = m[src[n]];
        any = true;
      }
  }
  if (!any) throw AutosegError("atlas '" + atlasName + "' has segments but no labelled voxel: nothing to carry to the target; check that it is the right file");
  return out;
}

}  // namespace fivrs::autoseg
