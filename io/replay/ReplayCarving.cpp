#include "ReplayCarving.h"

#include <algorithm>
#include <stdexcept>

#include "io/recording/SessionReader.h"
#include "io/DataSource.h"
#include "io/Sha256.h"

namespace fivrs::recording {

std::vector<uint8_t> removedMaskAt(const Recording& rec, const ImageGeometry& g, double untilTime) {
  if (rec.meta.geometry.dims != g.dims)
    throw std::runtime_error("the recording was made on a " + std::to_string(rec.meta.geometry.dims[0]) + "x" +
                             std::to_string(rec.meta.geometry.dims[1]) + "x" + std::to_string(rec.meta.geometry.dims[2]) +
                             " grid, the anatomy has " + std::to_string(g.dims[0]) + "x" + std::to_string(g.dims[1]) +
                             "x" + std::to_string(g.dims[2]));
  std::vector<uint8_t> mask(g.voxelCount(), 0);
  auto at = [&](int i, int j, int k) -> uint8_t* {
    const Index3 ijk{i, j, k};
    return g.contains(ijk) ? &mask[g.linearIndex(i, j, k)] : nullptr;
  };
  // Readers give both in file order; sort anyway so a hand-merged recording still replays right.
  std::vector<const sim::VoxelRemoval*> removals;
  for (const auto& r : rec.removals) removals.push_back(&r);
  std::stable_sort(removals.begin(), removals.end(), [](auto* a, auto* b) { return a->eventIndex < b->eventIndex; });
  std::vector<const sim::VoxelRestoration*> restorations;
  for (const auto& r : rec.restorations) restorations.push_back(&r);
  std::stable_sort(restorations.begin(), restorations.end(),
                   [](auto* a, auto* b) { return a->removalsBefore < b->removalsBefore; });
  std::size_t next = 0;
  auto restoreUpTo = [&](uint64_t removalsSoFar) {
    for (; next < restorations.size() && restorations[next]->removalsBefore <= removalsSoFar; ++next) {
      const sim::VoxelRestoration& r = *restorations[next];
      if (r.time > untilTime) { next = restorations.size(); return; }
      if (uint8_t* m = at(r.i, r.j, r.k)) *m = 0;
    }
  };
  for (const sim::VoxelRemoval* r : removals) {
    restoreUpTo(r->eventIndex);
    if (r->time > untilTime) break;
    if (uint8_t* m = at(r->i, r->j, r->k)) *m = 1;
  }
  restoreUpTo(std::numeric_limits<uint64_t>::max());
  return mask;
}

std::string anatomySha256(const Dataset& anatomy) {
  return sha256Hex(anatomy.image->bytes().data(), anatomy.image->bytes().size());
}

std::shared_ptr<Dataset> loadRecordedAnatomy(const Recording& rec, const std::string& path) {
  const std::vector<std::string> candidates = path.empty() ? anatomyCandidates(rec) : std::vector<std::string>{path};
  if (candidates.empty())
    throw std::runtime_error("the anatomy '" + rec.meta.anatomy +
                             "' was not found next to the recording; give it with --anatomy PATH");
  std::string tried;
  for (const std::string& c : candidates) {
    const LoadResult loaded = loadDataSource(c);
    if (!loaded.ok()) {
      tried += "\n  " + c + ": " + loaded.error;
      continue;
    }
    for (const auto& d : loaded.datasets)
      if (rec.meta.anatomySha256.empty() || anatomySha256(*d) == rec.meta.anatomySha256) return d;
    tried += "\n  " + c + ": not the anatomy of this recording (its SHA-256 differs)";
  }
  throw std::runtime_error("no anatomy matching the recording (" + rec.meta.anatomy + ", SHA-256 " +
                           rec.meta.anatomySha256.substr(0, 12) + "...) was found:" + tried);
}

}  // namespace fivrs::recording
