#pragma once
// The final-product score of a drilled cavity against an expert reference (the FIVRS paper's
// future work, "predicted anatomy to remove"): the reference is, for each voxel of one anatomy's
// grid, the fraction of the expert sessions that removed it; a session's removed voxels are
// scored against the voxels removed by at least half of them. Plain arithmetic on masks: the
// recordings are read in io/replay/ExpertReference.h, which fills these.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/ImageGeometry.h"

namespace fivrs::sim {

// A voxel belongs to the expert cavity when at least this fraction of the experts removed it.
constexpr float kExpertCavityFraction = 0.5f;

// Counts, over masks added one by one (one per expert session, one byte per voxel of `geometry`,
// non-zero where removed), how many removed each voxel; fractions() divides by the number added.
class RemovalFrequency {
 public:
  explicit RemovalFrequency(const ImageGeometry& geometry);

  // Throws std::invalid_argument when `removed` is not one byte per voxel of the grid.
  void add(const std::vector<uint8_t>& removed);

  const ImageGeometry& geometry() const { return geometry_; }
  std::size_t sessions() const { return sessions_; }
  // count / sessions per voxel, float32 (all zero before anything is added), into `out`: one
  // float per voxel of the grid (a 512^3 anatomy's reference is written in place, not copied).
  void fractionsInto(float* out) const;
  std::vector<float> fractions() const;

 private:
  ImageGeometry geometry_;
  // 16 bits: a 512^3 anatomy's counts take 268 MB, and no study has 65535 expert sessions
  // (add() refuses the next one).
  std::vector<uint16_t> counts_;
  std::size_t sessions_ = 0;
};

struct FinalProductScore {
  // 2|R and E| / (|R| + |E|) of the removed voxels R and the expert cavity E; NaN when both are
  // empty (nothing to compare: JSON null).
  double dice = 0;
  double removedOutsideMm3 = 0;  // |R \ E| voxels x the voxel volume
  double expertVolumeMm3 = 0;    // |E| voxels x the voxel volume
  // Per critical structure, the burr surface's closest approach over the session (mm; negative:
  // the burr reached into it). Only structures the recording measured.
  std::vector<std::pair<std::string, double>> closestCriticalMm;
  // What the score leaves out and why (a structure without recorded distances...).
  std::vector<std::string> notes;

  // INTERFACES.md's "final_product" object: {"dice", "removed_outside_mm3", "expert_volume_mm3",
  // "closest_critical_mm": {name: mm}} plus "notes" when there are any.
  std::string toJson(int indent = 2) const;
};

// Dice, outside volume and expert volume of `removed` (one byte per voxel) against `fraction`
// (one float per voxel), both on `geometry`; closestCriticalMm and notes are left empty. Throws
// std::invalid_argument when either is not one value per voxel of the grid.
FinalProductScore scoreCavity(const std::vector<uint8_t>& removed, const std::vector<float>& fraction,
                              const ImageGeometry& geometry);
// The same over `fractionCount` floats at `fraction` (a reference volume's voxels, not copied).
FinalProductScore scoreCavity(const std::vector<uint8_t>& removed, const float* fraction, std::size_t fractionCount,
                              const ImageGeometry& geometry);

}  // namespace fivrs::sim
