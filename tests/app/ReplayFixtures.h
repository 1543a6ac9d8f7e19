#pragma once
// Recordings for the replay tests, made the way the workstation makes them: the real drilling
// simulation, ticked like SimulationThread does, published to a real SessionRecorder. A hook
// between ticks lets a test undo a stroke (the scenario format has no undo), so recordings carry
// restorations too.
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "../sim/DrillFixtures.h"
#include "io/DataSource.h"
#include "io/DatasetWriter.h"
#include "io/recording/RecordingMetadata.h"
#include "io/replay/ReplayCarving.h"
#include "io/recording/SessionRecorder.h"
#include "sim/DrillSimulation.h"
#include "sim/Scenario.h"

namespace fivrs::test {

// A 10 mm bone block with a critical nerve bar 1.5 mm above the stroke's axis, written to `path`
// (a .seg.nrrd) and read back, so that the recording names a file that can be found.
inline std::shared_ptr<Dataset> writeBlockAnatomy(const std::string& path) {
  std::string error;
  auto block = makeBlock(10.0, 0.25, [](double x, double, double z) { return z >= 6.5 && z <= 7.0 && x >= 2; });
  if (!writeDataset(*block, path, &error)) throw std::runtime_error(error);
  LoadResult loaded = loadDataSource(path);
  if (!loaded.ok()) throw std::runtime_error(loaded.error);
  return loaded.datasets.front();
}

// In through the face x = 0 with a 2 mm burr, out, a stroke undone at 2.2 s, the same path again
// further in (near the nerve: a warning), a change to a 4 mm diamond and out. 4.5 s at 1 kHz.
inline const char* kReplayScenario = R"({"rate_hz": 1000, "waypoints": [
  {"t": 0, "tip": [-3, 5, 5], "axis": [-1, 0, 0], "drill_on": true, "burr_mm": 2, "burr_type": "cutting", "speed": 1},
  {"t": 1.5, "tip": [3, 5, 5], "drill_on": true, "speed": 1},
  {"t": 1.8, "tip": [-3, 5, 5], "drill_on": false, "speed": 0},
  {"t": 2.5, "tip": [-3, 5, 5], "drill_on": true, "speed": 1},
  {"t": 3.5, "tip": [4, 5, 5.3], "drill_on": true, "speed": 1},
  {"t": 3.8, "tip": [4, 5, 5.3], "drill_on": false, "burr_mm": 4, "burr_type": "diamond", "speed": 0},
  {"t": 4.5, "tip": [-3, 5, 5]}]})";

struct RecordOptions {
  std::string folder;
  std::string sessionId;
  double batchSeconds = 2.0;
  double undoAt = 2.2;  // undoLastStroke() at this time; < 0: never
};

// Records kReplayScenario (or `scenarioJson`) on `anatomy`; returns the recorder's session id.
inline std::string recordSession(const Dataset& anatomy, const RecordOptions& o,
                                 const std::string& scenarioJson = kReplayScenario) {
  const sim::Scenario scenario = sim::parseScenario(scenarioJson);
  sim::DrillSimulation simulation(anatomy);
  sim::DrillParameters params = simulation.parameters();
  params.rateHz = scenario.rateHz;
  simulation.setParameters(params);
  simulation.setBackpressure(sim::Backpressure::Wait);
  simulation.waitForCriticalDistances();  // every tick's critical_distance known: repeatable files
  sim::ChannelOptions channelOptions;
  channelOptions.occupancy = false;
  auto channel = std::make_shared<sim::SimulationChannel>(channelOptions);
  simulation.subscribe(channel);

  recording::RecorderOptions ro;
  ro.folder = o.folder;
  ro.sessionId = o.sessionId;
  ro.batchSeconds = o.batchSeconds;
  ro.initialBurr = scenario.waypoints.front().burr;
  recording::SessionRecorder recorder(
      ro, recording::RecordingMetadata::fromDataset(anatomy, recording::anatomySha256(anatomy), "P07"), *channel);
  if (!recorder.start()) throw std::runtime_error(recorder.lastError());
  const auto ticks = uint64_t(std::floor(scenario.duration() * scenario.rateHz + 1e-9)) + 1;
  bool undone = o.undoAt < 0;
  for (uint64_t tick = 0; tick < ticks; ++tick) {
    const double time = double(tick) / scenario.rateHz;
    if (!undone && time >= o.undoAt) {
      simulation.undoLastStroke();
      undone = true;
    }
    sim::Burr burr;
    const sim::DrillInput input = scenario.inputAt(time, &burr);
    simulation.setBurr(burr);
    simulation.step(input);
  }
  simulation.finish();
  recorder.stop();
  if (!recorder.ok()) throw std::runtime_error(recorder.lastError());
  return recorder.sessionId();
}

}  // namespace fivrs::test
