#pragma once
// Applies the simulation's occupancy changes to the copy the views display (Dataset::occupancy),
// returning the box they touched, so the renderer uploads only that box.
#include <cstddef>

#include "sim/streams/SimulationOutput.h"
#include "core/Volume.h"

namespace fivrs::sim {

VoxelBox applyOccupancyChanges(Volume& occupancy, const OccupancyChange* changes, std::size_t count);

}  // namespace fivrs::sim
