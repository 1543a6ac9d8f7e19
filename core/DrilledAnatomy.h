#pragma once
// The anatomy as drilled, given which voxels are gone: the one place that turns a removal mask
// into a data set. The live session (its removal rule: sim::MaterialGrid::removedMask), the
// replay of a recording (io/replay: the recorded removals) and the command line all use it, so
// the saved, replayed and shown results cannot differ.
#include <cstdint>
#include <memory>
#include <vector>

#include "Dataset.h"

namespace fivrs {

// The anatomy with the voxels where `removed` is non-zero gone: its segmentation with them
// cleared in every layer, the image following when the image is label layer 0 (seg.nrrd), and
// an occupancy for the views (0 where removed, 255 elsewhere).
std::shared_ptr<Dataset> drilledAnatomy(const Dataset& anatomy, const std::vector<uint8_t>& removed);

}  // namespace fivrs
