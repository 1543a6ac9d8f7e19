#include "SimulationChannel.h"

namespace fivrs::sim {

SimulationChannel::SimulationChannel(const ChannelOptions& o) {
  if (o.occupancy) occupancy_ = std::make_unique<SpscRing<OccupancyChange>>(o.occupancyCapacity);
  if (o.removals) {
    removals_ = std::make_unique<SpscRing<VoxelRemoval>>(o.removalCapacity);
    restorations_ = std::make_unique<SpscRing<VoxelRestoration>>(o.removalCapacity);
  }
  if (o.states) states_ = std::make_unique<SpscRing<DrillState>>(o.stateCapacity);
  if (o.events) events_ = std::make_unique<SpscRing<SimEvent>>(o.eventCapacity);
}

}  // namespace fivrs::sim
