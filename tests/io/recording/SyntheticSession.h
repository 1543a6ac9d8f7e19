#pragma once
// A drilling session made up in code, tick by tick, and a producer that pushes it into a
// SimulationChannel the way the haptic thread does: per tick the removals, restorations and
// events, then the state. Used by the recorder tests and the storage probe.
#include <cstdint>
#include <vector>

#include "io/recording/RecordingMetadata.h"
#include "sim/streams/SimulationChannel.h"

namespace fivrs::rectest {

struct SyntheticOptions {
  double seconds = 10.0;
  double rateHz = 1000.0;
  double burstEvery = 0.05;   // s between removal bursts while cutting
  int burstSize = 300;        // removals per burst (6000/s)
  double burrChangeAt = 40.0; // s; 4 mm cutting before, 2 mm diamond after
  double undoAt = 20.0;       // s; restores the last 500 removals
  uint32_t seed = 7;
};

struct SyntheticSession {
  std::vector<sim::DrillState> states;
  std::vector<sim::VoxelRemoval> removals;
  std::vector<sim::VoxelRestoration> restorations;
  std::vector<sim::SimEvent> events;
  // Per tick, where that tick's items start in the vectors above (size = ticks + 1).
  std::vector<std::size_t> removalStart, restorationStart, eventStart;

  static SyntheticSession make(const SyntheticOptions& options);
  // Two segments (Bone label 1, Facial nerve label 2 critical) on a 300^3 grid of 0.1 mm.
  static recording::RecordingMetadata metadata();

  // Pushes everything, in tick order, waiting (yield) while a ring is full. realtime: tick n is
  // pushed at n / rate seconds after the call. Returns false when a ring stayed full for
  // `stallSeconds` (the consumer stopped draining).
  bool push(sim::SimulationChannel& channel, bool realtime, double stallSeconds = 20.0) const;
};

}  // namespace fivrs::rectest
