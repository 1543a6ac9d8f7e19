#include "ScenarioRunner.h"

#include <cmath>

namespace fivrs::sim {

ScenarioRunSummary runScenario(DrillSimulation& sim, const Scenario& scenario, const ScenarioRunOptions& options) {
  DrillParameters params = sim.parameters();
  params.rateHz = scenario.rateHz;
  sim.setParameters(params);
  for (const auto& c : options.channels) sim.subscribe(c);
  // A script is repeatable: its distances are known from the first tick on.
  sim.waitForCriticalDistances();

  // Ticks up to and including the last waypoint's time.
  const uint64_t ticks = uint64_t(std::floor(scenario.duration() * scenario.rateHz + 1e-9)) + 1;
  SimulationThread loop(sim);
  loop.start(
      [&](uint64_t tick, double time, DrillInput& input, Burr& burr) {
        if (tick >= ticks) return false;
        if (tick > 0 && options.afterTick) options.afterTick(sim.state());
        input = scenario.inputAt(time, &burr);
        return true;
      },
      options.pacing);
  loop.wait();
  if (options.afterTick && ticks > 0) options.afterTick(sim.state());

  ScenarioRunSummary s;
  s.ticks = loop.ticks();
  s.removedVolumeMm3 = sim.removedVolumeMm3();
  s.removedBySegment = sim.removedBySegment();
  s.warnings = sim.warningCount();
  s.maxForceN = sim.maxForceN();
  s.worstTickMicros = loop.worstTickMicros();
  return s;
}

}  // namespace fivrs::sim
