#include "InfoJson.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "Sha256.h"

namespace fivrs {

namespace {
using json = nlohmann::ordered_json;  // keeps the INTERFACES.md field order

json vec(const double* v, int n) {
  json a = json::array();
  for (int i = 0; i < n; ++i) a.push_back(v[i] == 0.0 ? 0.0 : v[i]);  // no "-0.0" in reports
  return a;
}

json volumeJson(const Dataset& d) {
  const ImageGeometry& g = d.geometry();
  const auto [lo, hi] = d.image->range();
  json v;
  v["id"] = d.id;
  v["description"] = d.description;
  v["modality"] = d.modality;
  v["dims"] = {g.dims[0], g.dims[1], g.dims[2]};
  v["spacing"] = vec(g.spacing.data(), 3);
  v["origin"] = vec(g.origin.data(), 3);
  v["direction"] = vec(g.direction.data(), 9);
  v["scalar_type"] = scalarTypeName(d.image->scalarType());
  v["range"] = {lo, hi};
  v["data_sha256"] = sha256Hex(d.image->bytes().data(), d.image->bytes().size());
  json warnings = json::array();
  for (const Warning& w : d.warnings) warnings.push_back({{"code", w.code}, {"message", w.message}});
  v["warnings"] = warnings;
  json segments = json::array();
  if (d.segmentation) {
    const auto counts = d.segmentation->voxelCounts();
    const auto& segs = d.segmentation->segments();
    for (std::size_t s = 0; s < segs.size(); ++s) {
      segments.push_back({{"name", segs[s].name},
                          {"label_value", segs[s].labelValue},
                          {"layer", segs[s].layer},
                          {"color", {segs[s].color.r, segs[s].color.g, segs[s].color.b}},
                          {"voxels", counts[s]},
                          {"critical", segs[s].critical},
                          {"material", tissueMaterialKey(segs[s].material)},
                          {"hardness", segs[s].hardness}});
    }
  }
  v["segments"] = segments;
  return v;
}
}  // namespace

std::string infoJson(const LoadResult& r) {
  json out;
  out["path"] = r.path;
  out["format"] = r.format;
  json volumes = json::array();
  for (const auto& d : r.datasets) volumes.push_back(volumeJson(*d));
  out["volumes"] = volumes;
  json rejected = json::array();
  for (const auto& x : r.rejected)
    rejected.push_back({{"id", x.id}, {"files", x.files}, {"reason", x.reason}});
  out["rejected"] = rejected;
  return out.dump(2);
}

std::string infoText(const LoadResult& r) {
  std::ostringstream s;
  s << r.path << " (" << r.format << ")\n";
  for (const auto& d : r.datasets) {
    const ImageGeometry& g = d->geometry();
    const auto [lo, hi] = d->image->range();
    s << "  " << d->name << " [" << d->modality << "] " << g.dims[0] << " x " << g.dims[1] << " x "
      << g.dims[2] << " voxels of " << g.spacing[0] << " x " << g.spacing[1] << " x " << g.spacing[2]
      << " mm, " << scalarTypeName(d->image->scalarType()) << " " << lo << ".." << hi << "\n";
    for (const Warning& w : d->warnings) s << "  warning " << w.code << ": " << w.message << "\n";
    if (d->segmentation) {
      const auto counts = d->segmentation->voxelCounts();
      const auto& segs = d->segmentation->segments();
      for (std::size_t i = 0; i < segs.size(); ++i)
        s << "    " << segs[i].labelValue << "  " << segs[i].name << "  " << counts[i] << " voxels"
          << "  " << tissueMaterialKey(segs[i].material) << (segs[i].critical ? "  (critical)" : "") << "\n";
    }
  }
  for (const auto& x : r.rejected) s << "  rejected " << x.id << " (" << x.files << " files): " << x.reason << "\n";
  return s.str();
}

}  // namespace fivrs
