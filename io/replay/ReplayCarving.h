#pragma once
// A recording's voxel removals applied to its anatomy: what `fivrs-cli replay`, `render --carve`
// and the Recordings dock show. Removals and undo/reset restorations are applied in the order
// they happened (a restoration sits between two removal event indices), so the result is the
// simulation's own final volume, exactly.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "io/recording/Recording.h"
#include "core/Dataset.h"
#include "core/DrilledAnatomy.h"

namespace fivrs::recording {

// One byte per voxel of `geometry`: 1 where the recording had removed the voxel by `untilTime`
// (seconds, inclusive). Throws std::runtime_error when the recording's grid is not `geometry`.
std::vector<uint8_t> removedMaskAt(const Recording& recording, const ImageGeometry& geometry,
                                   double untilTime = std::numeric_limits<double>::infinity());

// The anatomy with those voxels gone: core/DrilledAnatomy.h's drilledAnatomy(anatomy, mask).

// The anatomy a recording was made on: `path` when given, else the candidates next to the
// recording (anatomyCandidates), each accepted only if its SHA-256 matches the recording's.
// Throws std::runtime_error saying what was tried.
std::shared_ptr<Dataset> loadRecordedAnatomy(const Recording& recording, const std::string& path = {});

// The SHA-256 a recording stores for its anatomy (of the image voxels, as `info` reports it).
std::string anatomySha256(const Dataset& anatomy);

}  // namespace fivrs::recording
