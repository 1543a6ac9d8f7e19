#pragma once
// One consumer's view of the simulation: its own rings for each kind of output, so the render
// thread, the recorder and the metrics never share a queue. A consumer subscribes before the
// simulation starts and drains at its own pace; what it did not ask for is not copied.
#include <atomic>
#include <cstddef>
#include <memory>

#include "SimulationOutput.h"
#include "SpscRing.h"

namespace fivrs::sim {

struct ChannelOptions {
  bool occupancy = true;  // fractional material changes (render thread)
  bool removals = true;   // voxels that crossed to removed, and restorations (recorder, metrics)
  bool states = true;     // every tick's poses and forces
  bool events = true;     // drill on/off, burr changes, warnings...
  // Room for about a second at 1 kHz with a 6 mm burr cutting at full rate.
  std::size_t occupancyCapacity = 1 << 20;
  std::size_t removalCapacity = 1 << 18;
  std::size_t stateCapacity = 1 << 13;
  std::size_t eventCapacity = 1 << 12;
};

class SimulationChannel {
 public:
  explicit SimulationChannel(const ChannelOptions& options = {});

  // Null for the outputs this channel did not ask for.
  SpscRing<OccupancyChange>* occupancy() { return occupancy_.get(); }
  SpscRing<VoxelRemoval>* removals() { return removals_.get(); }
  SpscRing<VoxelRestoration>* restorations() { return restorations_.get(); }
  SpscRing<DrillState>* states() { return states_.get(); }
  SpscRing<SimEvent>* events() { return events_.get(); }

  // Values the producer had to hold back because a ring was full (they are delivered later, in
  // order; nothing is dropped). A consumer that sees this grow is too slow.
  std::size_t heldBack() const { return heldBack_.load(std::memory_order_relaxed); }
  void setHeldBack(std::size_t n) { heldBack_.store(n, std::memory_order_relaxed); }
  // Whether a simulation publishes to this channel (set by the publisher's thread). After it
  // turns false nothing more arrives: the consumer can drain for the last time.
  bool subscribed() const { return subscribed_.load(std::memory_order_acquire); }
  void setSubscribed(bool on) { subscribed_.store(on, std::memory_order_release); }

 private:
  std::unique_ptr<SpscRing<OccupancyChange>> occupancy_;
  std::unique_ptr<SpscRing<VoxelRemoval>> removals_;
  std::unique_ptr<SpscRing<VoxelRestoration>> restorations_;
  std::unique_ptr<SpscRing<DrillState>> states_;
  std::unique_ptr<SpscRing<SimEvent>> events_;
  std::atomic<std::size_t> heldBack_{0};
  std::atomic<bool> subscribed_{false};
};

}  // namespace fivrs::sim
