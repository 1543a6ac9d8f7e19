#pragma once
// A small synthetic temporal bone for the atlas tests: a bone ellipsoid holding a fluid sphere
// (the labyrinth), a nerve tube, a vessel lobe and an air canal, on grids of at most 48^3, and
// the ways to move it whose answers are known (a signed axis permutation, a rigid motion plus a
// smooth deformation). Nothing here reads back from the code under test.
#include <cmath>
#include <functional>
#include <memory>

#include "core/Segmentation.h"

namespace autosegtest {

using namespace fivrs;

enum Label : uint8_t { kBone = 1, kLabyrinth = 2, kNerve = 3, kSinus = 4, kEac = 5 };

inline ImageGeometry cube(int n, double mm = 1.0, Vec3 origin = {0, 0, 0}) {
  ImageGeometry g;
  g.dims = {n, n, n};
  g.spacing = {mm, mm, mm};
  g.origin = origin;
  return g;
}

inline std::vector<Segment> anatomySegments() {
  auto seg = [](const char* name, int label, Color c) {
    Segment s;
    s.id = std::string("Segment_") + std::to_string(label);
    s.name = name;
    s.labelValue = label;
    s.color = c;
    return s;
  };
  return {seg("Bone", kBone, {1.0, 0.976, 0.859}), seg("Bony_Labyrinth", kLabyrinth, {0.357, 0.482, 0.357}),
          seg("Facial_Nerve", kNerve, {0.957, 0.839, 0.192}), seg("Sinus_+_Dura", kSinus, {0.431, 0.722, 0.820}),
          seg("EAC", kEac, {1.0, 0.882, 0.839})};
}

// The label at a physical point (mm) of the anatomy, centred at (24, 24, 24).
inline uint8_t anatomyAt(const Vec3& p) {
  const double x = p[0], y = p[1], z = p[2];
  auto sq = [](double v) { return v * v; };
  const bool inBone = sq((x - 24) / 18) + sq((y - 24) / 15) + sq((z - 24) / 13) <= 1;
  if (sq(x - 30) + sq(y - 20) + sq(z - 27) <= sq(4.5)) return kLabyrinth;
  if (sq(x - 18) + sq(y - 29) <= sq(1.8) && z >= 14 && z <= 34) return kNerve;
  if (sq((x - 13) / 5) + sq((y - 14) / 8) + sq((z - 20) / 6) <= 1) return kSinus;
  if (sq(y - 32) + sq(z - 19) <= sq(3.2) && x >= 12 && x <= 22) return kEac;  // inside the bone: air next to air has no edge to register
  return inBone ? kBone : 0;
}

// A segmentation whose voxel centre p gets anatomyAt(map(p)).
inline std::shared_ptr<Segmentation> anatomy(const ImageGeometry& g, const std::function<Vec3(const Vec3&)>& map) {
  auto s = std::make_shared<Segmentation>(g, 1);
  s->segments() = anatomySegments();
  uint8_t* v = s->layer(0).data<uint8_t>();
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i)
        v[g.linearIndex(i, j, k)] = anatomyAt(map(g.indexToPhysical({double(i), double(j), double(k)})));
  return s;
}
inline std::shared_ptr<Segmentation> anatomy(const ImageGeometry& g) {
  return anatomy(g, [](const Vec3& p) { return p; });
}

// A CT-like image of labels: the tissue HU of the synthetic table (air -1000, bone 1500, fluid
// 10, soft tissue 40, vessel 50) plus a deterministic ripple of +-20 HU standing for noise.
inline Volume ctLike(const Segmentation& s) {
  const float hu[] = {-1000, 1500, 10, 40, 50, -1000};
  Volume v(s.geometry(), ScalarType::Int16);
  const uint8_t* l = s.layer(0).data<uint8_t>();
  int16_t* out = v.data<int16_t>();
  for (std::size_t n = 0; n < v.voxelCount(); ++n)
    out[n] = static_cast<int16_t>(hu[l[n]] + 20 * std::sin(0.7 * double(n)));
  return v;
}

inline double dice(const Volume& a, const Volume& b, uint8_t label) {
  std::size_t na = 0, nb = 0, both = 0;
  for (std::size_t n = 0; n < a.voxelCount(); ++n) {
    const bool x = a.data<uint8_t>()[n] == label, y = b.data<uint8_t>()[n] == label;
    na += x;
    nb += y;
    both += x && y;
  }
  return na + nb ? 2.0 * double(both) / double(na + nb) : 1.0;
}

// Centroid of a label in mm.
inline Vec3 centroid(const Volume& v, uint8_t label) {
  const ImageGeometry& g = v.geometry();
  double s[3] = {0, 0, 0}, n = 0;
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i)
        if (v.data<uint8_t>()[g.linearIndex(i, j, k)] == label) {
          s[0] += i, s[1] += j, s[2] += k, n += 1;
        }
  return g.indexToPhysical({s[0] / n, s[1] / n, s[2] / n});
}

}  // namespace autosegtest
