#include "ReplayCarver.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace fivrs {

namespace {

std::string dimsText(const Index3& d) {
  return std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]);
}

}  // namespace

ReplayCarver::ReplayCarver(const recording::Recording& rec, const ImageGeometry& g) : dims_(g.dims) {
  if (rec.meta.geometry.dims != g.dims)
    throw std::runtime_error("the recording was made on a " + dimsText(rec.meta.geometry.dims) +
                             " grid, the anatomy has " + dimsText(g.dims));
  if (g.voxelCount() >= std::numeric_limits<uint32_t>::max())
    throw std::runtime_error("the anatomy grid " + dimsText(g.dims) + " is too large to replay");

  // Readers give both in file order; sorted anyway (stable) so a hand-merged recording replays
  // exactly as removedMaskAt replays it.
  std::vector<const sim::VoxelRemoval*> removals;
  removals.reserve(rec.removals.size());
  for (const auto& r : rec.removals) removals.push_back(&r);
  std::stable_sort(removals.begin(), removals.end(), [](auto* a, auto* b) { return a->eventIndex < b->eventIndex; });
  std::vector<const sim::VoxelRestoration*> restorations;
  restorations.reserve(rec.restorations.size());
  for (const auto& r : rec.restorations) restorations.push_back(&r);
  std::stable_sort(restorations.begin(), restorations.end(),
                   [](auto* a, auto* b) { return a->removalsBefore < b->removalsBefore; });

  ops_.reserve(removals.size() + restorations.size());
  times_.reserve(removals.size() + restorations.size());
  double latest = -std::numeric_limits<double>::infinity();
  auto add = [&](double time, int32_t i, int32_t j, int32_t k, uint8_t value) {
    // Out-of-grid rows (a damaged file) change nothing in removedMaskAt either.
    if (!g.contains({i, j, k})) return;
    latest = std::max(latest, time);
    ops_.push_back({static_cast<uint32_t>(g.linearIndex(i, j, k)), value, 0});
    times_.push_back(latest);
  };
  std::size_t next = 0;
  auto restoreUpTo = [&](uint64_t removalsSoFar) {
    for (; next < restorations.size() && restorations[next]->removalsBefore <= removalsSoFar; ++next) {
      const sim::VoxelRestoration& r = *restorations[next];
      add(r.time, r.i, r.j, r.k, 255);
    }
  };
  for (const sim::VoxelRemoval* r : removals) {
    restoreUpTo(r->eventIndex);
    add(r->time, r->i, r->j, r->k, 0);
  }
  restoreUpTo(std::numeric_limits<uint64_t>::max());
}

std::size_t ReplayCarver::positionAt(double time) const {
  return static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), time) - times_.begin());
}

void ReplayCarver::grow(VoxelBox& box, uint32_t voxel) const {
  const auto nx = static_cast<uint32_t>(dims_[0]), ny = static_cast<uint32_t>(dims_[1]);
  const Index3 ijk{static_cast<int>(voxel % nx), static_cast<int>((voxel / nx) % ny), static_cast<int>(voxel / (nx * ny))};
  if (box.empty()) {
    box.lo = box.hi = ijk;
    return;
  }
  for (int a = 0; a < 3; ++a) {
    box.lo[a] = std::min(box.lo[a], ijk[a]);
    box.hi[a] = std::max(box.hi[a], ijk[a]);
  }
}

VoxelBox ReplayCarver::seek(std::size_t position, uint8_t* occupancy) {
  position = std::min(position, ops_.size());
  VoxelBox box;
  if (!occupancy) return box;
  // Each write remembers what it overwrote, so undoing in reverse order is exact whatever the
  // recording holds (a voxel removed, restored and removed again; a duplicated row).
  for (; position_ < position; ++position_) {
    Op& op = ops_[position_];
    op.before = occupancy[op.voxel];
    occupancy[op.voxel] = op.value;
    removedNow_ += std::size_t(op.value == 0) - std::size_t(op.before == 0);
    grow(box, op.voxel);
  }
  for (; position_ > position; --position_) {
    const Op& op = ops_[position_ - 1];
    occupancy[op.voxel] = op.before;
    removedNow_ += std::size_t(op.before == 0) - std::size_t(op.value == 0);
    grow(box, op.voxel);
  }
  return box;
}

}  // namespace fivrs
