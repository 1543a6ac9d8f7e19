#include "SideFinder.h"

#include <cctype>
#include <cmath>
#include <optional>

namespace fivrs::autoseg {

const char* sideName(Side side) {
  switch (side) {
    case Side::Left: return "left";
    case Side::Right: return "right";
    case Side::Unknown: break;
  }
  return "unknown";
}

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// LPS centroid of the first segment whose lowercase name contains one of `keys`.
std::optional<Vec3> centroid(const Segmentation& seg, std::initializer_list<const char*> keys) {
  for (const Segment& s : seg.segments()) {
    const std::string name = lower(s.name);
    bool hit = false;
    for (const char* k : keys) hit = hit || name.find(k) != std::string::npos;
    if (!hit || s.layer < 0 || s.layer >= seg.layerCount()) continue;
    const ImageGeometry& g = seg.geometry();
    const uint8_t* labels = seg.layer(s.layer).data<uint8_t>();
    double sum[3] = {0, 0, 0}, count = 0;
    for (int k = 0; k < g.dims[2]; ++k)
      for (int j = 0; j < g.dims[1]; ++j)
        for (int i = 0; i < g.dims[0]; ++i)
          if (labels[g.linearIndex(i, j, k)] == s.labelValue) {
            sum[0] += i;
            sum[1] += j;
            sum[2] += k;
            count += 1;
          }
    if (count == 0) continue;
    return g.indexToPhysical({sum[0] / count, sum[1] / count, sum[2] / count});
  }
  return std::nullopt;
}

Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

}  // namespace

Side findSide(const Segmentation& segmentation) {
  const auto eac = centroid(segmentation, {"eac", "external auditory", "ear canal"});
  const auto iac = centroid(segmentation, {"iac", "internal auditory"});
  const auto ica = centroid(segmentation, {"ica", "carotid"});
  const auto sinus = centroid(segmentation, {"sigmoid", "sinus"});
  const auto labyrinth = centroid(segmentation, {"labyrinth", "cochlea"});
  if (!eac || !iac || !ica || !sinus || !labyrinth) return Side::Unknown;
  const Vec3 a = minus(*eac, *iac), b = minus(*ica, *sinus), c = minus(*labyrinth, *ica);
  const double triple = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                        a[2] * (b[0] * c[1] - b[1] * c[0]);
  const double scale = norm(a) * norm(b) * norm(c);
  if (scale <= 0 || std::abs(triple) < 0.1 * scale) return Side::Unknown;
  return triple > 0 ? Side::Right : Side::Left;
}

}  // namespace fivrs::autoseg
