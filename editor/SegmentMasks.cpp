#include "SegmentMasks.h"

#include <array>
#include <stdexcept>

namespace fivrs::editor {

namespace {

const Segment& segmentAt(const Segmentation& s, int index) {
  if (index < 0 || index >= static_cast<int>(s.segments().size()))
    throw std::out_of_range("no segment number " + std::to_string(index));
  const Segment& seg = s.segments()[static_cast<std::size_t>(index)];
  if (seg.layer < 0 || seg.layer >= s.layerCount() || seg.labelValue < 1 || seg.labelValue > 255)
    throw std::invalid_argument("segment '" + seg.name + "' has a label or layer that cannot exist");
  return seg;
}

// Per layer, which label values name a segment other than `self` (the others' voxels).
std::vector<std::array<bool, 256>> otherLabels(const Segmentation& s, int self) {
  std::vector<std::array<bool, 256>> owned(static_cast<std::size_t>(s.layerCount()));
  for (auto& l : owned) l.fill(false);
  for (std::size_t i = 0; i < s.segments().size(); ++i) {
    const Segment& seg = s.segments()[i];
    if (static_cast<int>(i) == self || seg.layer < 0 || seg.layer >= s.layerCount()) continue;
    if (seg.labelValue > 0 && seg.labelValue < 256) owned[static_cast<std::size_t>(seg.layer)][seg.labelValue] = true;
  }
  return owned;
}

void writeBox(Volume& layer, const VoxelBox& box, const std::vector<uint8_t>& voxels) {
  const ImageGeometry& g = layer.geometry();
  uint8_t* d = layer.data<uint8_t>();
  std::size_t n = 0;
  for (int k = box.lo[2]; k <= box.hi[2]; ++k)
    for (int j = box.lo[1]; j <= box.hi[1]; ++j)
      for (int i = box.lo[0]; i <= box.hi[0]; ++i) d[g.linearIndex(i, j, k)] = voxels[n++];
}

// The patch cut down to the box of voxels that differ on its own layer: another segment's layer
// usually changes in a small part of the edited segment's box.
LayerPatch tightened(const LayerPatch& p, const Volume& layer) {
  VoxelBox diff;
  std::size_t n = 0;
  for (int k = p.box.lo[2]; k <= p.box.hi[2]; ++k)
    for (int j = p.box.lo[1]; j <= p.box.hi[1]; ++j)
      for (int i = p.box.lo[0]; i <= p.box.hi[0]; ++i, ++n)
        if (p.before[n] != p.after[n]) diff.merge({{i, j, k}, {i, j, k}});
  if (diff == p.box) return p;
  LayerPatch out;
  out.layer = p.layer;
  out.box = diff;
  out.after = readBox(layer, diff);
  out.before.reserve(out.after.size());
  const auto w = static_cast<std::size_t>(p.box.hi[0] - p.box.lo[0] + 1);
  const auto h = static_cast<std::size_t>(p.box.hi[1] - p.box.lo[1] + 1);
  for (int k = diff.lo[2]; k <= diff.hi[2]; ++k)
    for (int j = diff.lo[1]; j <= diff.hi[1]; ++j)
      for (int i = diff.lo[0]; i <= diff.hi[0]; ++i)
        out.before.push_back(p.before[(std::size_t(k - p.box.lo[2]) * h + std::size_t(j - p.box.lo[1])) * w +
                                      std::size_t(i - p.box.lo[0])]);
  return out;
}

}  // namespace

BinaryMask segmentMask(const Segmentation& segmentation, int index) {
  const Segment& seg = segmentAt(segmentation, index);
  BinaryMask mask(segmentation.geometry());
  const uint8_t* labels = segmentation.layer(seg.layer).data<uint8_t>();
  const auto value = static_cast<uint8_t>(seg.labelValue);
  for (std::size_t n = 0; n < mask.size(); ++n) mask.set(n, labels[n] == value);
  return mask;
}

std::vector<uint8_t> readBox(const Volume& layer, const VoxelBox& box) {
  std::vector<uint8_t> out;
  out.reserve(box.voxelCount());
  const ImageGeometry& g = layer.geometry();
  const uint8_t* d = layer.data<uint8_t>();
  for (int k = box.lo[2]; k <= box.hi[2]; ++k)
    for (int j = box.lo[1]; j <= box.hi[1]; ++j)
      for (int i = box.lo[0]; i <= box.hi[0]; ++i) out.push_back(d[g.linearIndex(i, j, k)]);
  return out;
}

void applyPatch(Segmentation& segmentation, const LayerPatch& patch, bool after) {
  writeBox(segmentation.layer(patch.layer), patch.box, after ? patch.after : patch.before);
}

std::vector<LayerPatch> writeSegmentMask(Segmentation& segmentation, int index, const BinaryMask& mask,
                                         OverwriteMode mode) {
  const Segment& seg = segmentAt(segmentation, index);
  if (mask.geometry().dims != segmentation.geometry().dims)
    throw std::invalid_argument("the mask is not on the segmentation's grid");
  const BinaryMask old = segmentMask(segmentation, index);
  const VoxelBox changed = differenceBox(old, mask);
  if (changed.empty()) return {};
  const auto others = otherLabels(segmentation, index);
  const int layers = segmentation.layerCount();
  // The before state of every layer over the changed box; layers that end up unchanged are
  // dropped again below, so undo keeps only what moved.
  std::vector<LayerPatch> patches(static_cast<std::size_t>(layers));
  for (int l = 0; l < layers; ++l) {
    patches[static_cast<std::size_t>(l)].layer = l;
    patches[static_cast<std::size_t>(l)].box = changed;
    patches[static_cast<std::size_t>(l)].before = readBox(segmentation.layer(l), changed);
  }
  const ImageGeometry& g = segmentation.geometry();
  std::vector<uint8_t*> data;
  for (int l = 0; l < layers; ++l) data.push_back(segmentation.layer(l).data<uint8_t>());
  const auto value = static_cast<uint8_t>(seg.labelValue);
  const auto own = static_cast<std::size_t>(seg.layer);
  for (int k = changed.lo[2]; k <= changed.hi[2]; ++k)
    for (int j = changed.lo[1]; j <= changed.hi[1]; ++j)
      for (int i = changed.lo[0]; i <= changed.hi[0]; ++i) {
        const std::size_t n = g.linearIndex(i, j, k);
        const bool was = old.at(n), now = mask.at(n);
        if (was == now) continue;
        if (!now) {
          data[own][n] = 0;
          continue;
        }
        bool taken = false;
        for (std::size_t l = 0; l < data.size(); ++l) taken = taken || others[l][data[l][n]];
        if (taken && mode == OverwriteMode::None) continue;
        for (std::size_t l = 0; l < data.size(); ++l)
          if (l != own && others[l][data[l][n]]) data[l][n] = 0;
        data[own][n] = value;
      }
  std::vector<LayerPatch> out;
  for (auto& p : patches) {
    p.after = readBox(segmentation.layer(p.layer), p.box);
    if (p.after != p.before) out.push_back(tightened(p, segmentation.layer(p.layer)));
  }
  return out;
}

}  // namespace fivrs::editor
