#include "RemovedVolume.h"

#include <string>

namespace fivrs {

namespace {

// Per layer, label value -> index of the first segment in table order that has it (-1: none).
std::vector<std::vector<int>> segmentLookup(const Segmentation& seg) {
  std::vector<std::vector<int>> byLayer(std::size_t(seg.layerCount()), std::vector<int>(256, -1));
  const auto& segments = seg.segments();
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Segment& x = segments[s];
    if (x.layer < 0 || x.layer >= seg.layerCount() || x.labelValue <= 0 || x.labelValue > 255) continue;
    int& slot = byLayer[std::size_t(x.layer)][std::size_t(x.labelValue)];
    if (slot < 0) slot = int(s);
  }
  return byLayer;
}

Segment labelled(const std::string& name, int label, const Color& color, double opacity, bool critical) {
  Segment s;
  s.id = "label_" + std::to_string(label);
  s.name = name;
  s.labelValue = label;
  s.color = color;
  s.opacity = opacity;
  s.critical = critical;
  return s;
}

}  // namespace

std::shared_ptr<Dataset> removedVolumeView(const Dataset& anatomy, const std::vector<uint8_t>& removed,
                                           const RemovedVolumeStyle& style) {
  if (!anatomy.hasSegments())
    throw std::invalid_argument("the anatomy '" + anatomy.name + "' has no segments: nothing to colour the removed volume by");
  const Segmentation& in = *anatomy.segmentation;
  const std::vector<Segment>& segments = in.segments();
  // Labels: 1..N removed per segment, then intact per critical segment, then "Intact anatomy".
  std::vector<uint8_t> removedLabel(segments.size()), intactLabel(segments.size());
  std::vector<Segment> out;
  int next = 1;
  for (std::size_t s = 0; s < segments.size() && next < 255; ++s) {
    const Segment& x = segments[s];
    removedLabel[s] = uint8_t(next);
    out.push_back(labelled(x.name + " (removed)", next++, x.critical ? style.violationColor : x.color, 1.0, x.critical));
  }
  for (std::size_t s = 0; s < segments.size() && next < 255; ++s) {
    if (!segments[s].critical) continue;
    intactLabel[s] = uint8_t(next);
    out.push_back(labelled(segments[s].name, next++, segments[s].color, style.intactCriticalOpacity, true));
  }
  if (next >= 255)
    throw std::invalid_argument("the anatomy '" + anatomy.name + "' has too many segments (" +
                                std::to_string(segments.size()) + ") for the removed-volume view");
  const uint8_t intactOther = uint8_t(next);
  out.push_back(labelled("Intact anatomy", next, style.intactColor, style.intactOpacity, false));
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (!segments[s].critical) intactLabel[s] = intactOther;

  const ImageGeometry& g = anatomy.geometry();
  const std::size_t n = g.voxelCount();
  auto seg = std::make_shared<Segmentation>(g, 1);
  uint8_t* labels = seg->layer(0).data<uint8_t>();
  const auto lookup = segmentLookup(in);
  for (int l = 0; l < in.layerCount(); ++l) {
    const uint8_t* src = in.layer(l).data<uint8_t>();
    const std::vector<int>& ofLabel = lookup[std::size_t(l)];
    for (std::size_t v = 0; v < n; ++v) {
      if (labels[v] || !src[v]) continue;  // the first layer that labels a voxel names it
      const int s = ofLabel[src[v]];
      if (s < 0) continue;
      labels[v] = v < removed.size() && removed[v] ? removedLabel[std::size_t(s)] : intactLabel[std::size_t(s)];
    }
  }
  seg->segments() = out;

  auto view = std::make_shared<Dataset>();
  view->id = anatomy.id + "#removed";
  view->name = anatomy.name + " (removed volume)";
  view->format = "seg.nrrd";
  view->sourcePath = anatomy.sourcePath;
  view->segmentation = seg;
  view->image = seg->layerPtr(0);
  return view;
}

VoxelBox removedExtent(const std::vector<uint8_t>& removed, const ImageGeometry& g) {
  VoxelBox box;  // empty
  const Index3& d = g.dims;
  std::size_t v = 0;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i, ++v)
        if (v < removed.size() && removed[v]) box.merge(VoxelBox{{i, j, k}, {i, j, k}});
  return box;
}

}  // namespace fivrs
