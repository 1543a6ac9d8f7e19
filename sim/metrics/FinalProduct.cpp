#include "FinalProduct.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace fivrs::sim {

namespace {

void checkSize(std::size_t got, const ImageGeometry& g, const char* what) {
  if (got != g.voxelCount())
    throw std::invalid_argument(std::string(what) + " has " + std::to_string(got) + " values, the grid " +
                                std::to_string(g.voxelCount()) + " voxels");
}

}  // namespace

RemovalFrequency::RemovalFrequency(const ImageGeometry& geometry)
    : geometry_(geometry), counts_(geometry.voxelCount(), 0) {}

void RemovalFrequency::add(const std::vector<uint8_t>& removed) {
  checkSize(removed.size(), geometry_, "the removal mask");
  if (sessions_ == std::numeric_limits<uint16_t>::max())
    throw std::invalid_argument("a reference counts at most 65535 sessions");
  for (std::size_t v = 0; v < removed.size(); ++v) counts_[v] = uint16_t(counts_[v] + (removed[v] != 0));
  ++sessions_;
}

void RemovalFrequency::fractionsInto(float* out) const {
  if (sessions_ == 0) {
    std::fill(out, out + counts_.size(), 0.0f);
    return;
  }
  // Divided in double, then rounded once: k/N is the float nearest the true fraction, so
  // "at least half" (k/N >= 0.5) is exact for any number of sessions a study has.
  const double n = double(sessions_);
  for (std::size_t v = 0; v < counts_.size(); ++v) out[v] = float(double(counts_[v]) / n);
}

std::vector<float> RemovalFrequency::fractions() const {
  std::vector<float> out(counts_.size());
  fractionsInto(out.data());
  return out;
}

FinalProductScore scoreCavity(const std::vector<uint8_t>& removed, const std::vector<float>& fraction,
                              const ImageGeometry& geometry) {
  return scoreCavity(removed, fraction.data(), fraction.size(), geometry);
}

FinalProductScore scoreCavity(const std::vector<uint8_t>& removed, const float* fraction, std::size_t fractionCount,
                              const ImageGeometry& geometry) {
  checkSize(removed.size(), geometry, "the removal mask");
  checkSize(fractionCount, geometry, "the reference");
  std::size_t both = 0, removedCount = 0, expert = 0;
  for (std::size_t v = 0; v < removed.size(); ++v) {
    const bool r = removed[v] != 0, e = fraction[v] >= kExpertCavityFraction;
    removedCount += r;
    expert += e;
    both += r && e;
  }
  FinalProductScore s;
  const double voxel = geometry.voxelVolumeMm3();
  s.dice = removedCount + expert == 0 ? std::numeric_limits<double>::quiet_NaN()
                                      : 2.0 * double(both) / double(removedCount + expert);
  s.removedOutsideMm3 = double(removedCount - both) * voxel;
  s.expertVolumeMm3 = double(expert) * voxel;
  return s;
}

std::string FinalProductScore::toJson(int indent) const {
  using Json = nlohmann::ordered_json;
  Json j;
  j["dice"] = std::isfinite(dice) ? Json(dice) : Json(nullptr);
  j["removed_outside_mm3"] = removedOutsideMm3;
  j["expert_volume_mm3"] = expertVolumeMm3;
  Json closest = Json::object();
  for (const auto& [name, mm] : closestCriticalMm) closest[name] = mm;
  j["closest_critical_mm"] = closest;
  if (!notes.empty()) j["notes"] = notes;
  return j.dump(indent);
}

}  // namespace fivrs::sim
