#pragma once
// Plays a Scenario through the real haptic loop (SimulationThread): as fast as possible for
// headless runs and tests, or in real time. The same path the workstation's live session uses,
// with the scripted poses standing in for the device.
#include <functional>
#include <memory>
#include <vector>

#include "DrillSimulation.h"
#include "Scenario.h"
#include "SimulationThread.h"

namespace fivrs::sim {

struct ScenarioRunOptions {
  Pacing pacing = Pacing::AsFastAsPossible;
  // Extra consumers (recorder, metrics); subscribed before the first tick.
  std::vector<std::shared_ptr<SimulationChannel>> channels;
  // Called on the simulation thread after each tick (tests use it to watch the proxy).
  std::function<void(const DrillState&)> afterTick;
};

struct ScenarioRunSummary {
  uint64_t ticks = 0;
  double removedVolumeMm3 = 0.0;
  std::vector<SegmentRemovalTotal> removedBySegment;
  std::size_t warnings = 0;
  double maxForceN = 0.0;
  double worstTickMicros = 0.0;
};

// Runs `scenario` on `simulation` (its parameters' rate is replaced by the scenario's rate).
ScenarioRunSummary runScenario(DrillSimulation& simulation, const Scenario& scenario,
                               const ScenarioRunOptions& options = {});

}  // namespace fivrs::sim
