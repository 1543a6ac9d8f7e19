#include "SegFixture.h"

namespace fivrs::segtest {

Segmentation makeTestSegmentation(const Dataset& scan) {
  const ImageGeometry& g = scan.geometry();
  Segmentation s(g, 2);
  const Volume& img = *scan.image;
  const auto [lo, hi] = img.range();
  const double bright = lo + 0.5 * (hi - lo), band = lo + 0.25 * (hi - lo);
  std::uint8_t* l0 = s.layer(0).data<std::uint8_t>();
  std::uint8_t* l1 = s.layer(1).data<std::uint8_t>();
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const std::size_t n = g.linearIndex(i, j, k);
        const double v = img.valueAt(n);
        if (v >= bright) l0[n] = 1;
        else if (v >= band && k >= 5) l0[n] = 2;
        if (i >= 90 && i < 170 && j >= 80 && j < 160 && k >= 6 && k < 14) l1[n] = 1;
      }
  Segment a;
  a.id = "Segment_1", a.name = "bright", a.labelValue = 1, a.layer = 0, a.color = {0.9, 0.2, 0.1};
  Segment b;
  b.id = "Segment_2", b.name = "band", b.labelValue = 2, b.layer = 0, b.color = {0.2, 0.8, 0.3};
  Segment c;
  c.id = "Segment_3", c.name = "box", c.labelValue = 1, c.layer = 1, c.color = {0.1, 0.3, 1.0};
  s.segments() = {a, b, c};
  return s;
}

std::vector<std::uint8_t> maskOf(const Segmentation& seg, const Segment& s) {
  const Volume& layer = seg.layer(s.layer);
  const std::uint8_t* v = layer.data<std::uint8_t>();
  std::vector<std::uint8_t> m(layer.voxelCount());
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = v[i] == s.labelValue;
  return m;
}

const Segment* byName(const Segmentation& s, const std::string& name) {
  for (const Segment& seg : s.segments())
    if (seg.name == name) return &seg;
  return nullptr;
}

}  // namespace fivrs::segtest
