#pragma once
// One drilling session, below every front: the workstation's Drill dock and fivrs-session (through
// app/drilling/DrillSession), fivrs-cli drill (a scenario) and the tests all start this. It owns the
// simulation, its haptic thread, the consumers' channels and the recorder, and keeps the rules the
// fronts share: what cannot be drilled, stale input stops the drill, a recording begins on the
// intact anatomy and ends cleanly while drilling goes on, what counts as removed.
//
// Plain C++ and threads (no Qt): a front adds its event loop, views, sound and devices.
// Threads: every member is called from one thread (the front's); the haptic thread runs inside
// start() / runScenario() and reads only what RealTimeIo gives it.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/Dataset.h"
#include "io/recording/SessionRecorder.h"
#include "sim/CtMaterials.h"
#include "sim/DrillParameters.h"
#include "sim/Scenario.h"
#include "sim/ScenarioRunner.h"
#include "sim/SimulationThread.h"
#include "sim/streams/DrillInput.h"
#include "sim/streams/LatestValue.h"
#include "sim/streams/SimulationChannel.h"

namespace fivrs::engine {

// What the haptic thread reads each tick and where the force goes, both called on that thread
// (neither may block or allocate).
struct RealTimeIo {
  sim::LatestValue<sim::DrillInput>* input = nullptr;  // the devices' newest input (this reader only)
  std::function<void(const Vec3& forceLps)> force;            // a haptic device; null: none
};

class DrillEngine {
 public:
  // The input the devices publish every few ms; silence this long means the front (and with it
  // the devices) stalled: the drill stops rather than keep the last command.
  static constexpr double kStaleInputSeconds = 0.25;

  // Null with *error = "'<name>' cannot be drilled: <why>" or "not enough memory to drill ...".
  // An anatomy without segments that is a CT is drilled from its Hounsfield units
  // (sim/CtMaterials.h, with `ctMaterials` or the default table): anatomy() is then the CT with
  // its derived material segmentation, and knowsCriticalStructures() is false.
  static std::unique_ptr<DrillEngine> create(std::shared_ptr<const Dataset> anatomy,
                                             const sim::DrillParameters& parameters = {}, std::string* error = nullptr,
                                             const sim::CtMaterialTable* ctMaterials = nullptr);
  ~DrillEngine();  // stops the loop and closes the recording

  const Dataset& anatomy() const { return *anatomy_; }
  std::shared_ptr<const Dataset> anatomyPtr() const { return anatomy_; }
  // True when the anatomy came from a CT's densities (no segmentation was given).
  bool drilledFromCt() const { return fromCt_; }
  // Whether any segment is critical: without one, no warning can ever sound.
  bool knowsCriticalStructures() const;
  sim::DrillSimulation& simulation() { return *sim_; }
  const sim::DrillSimulation& simulation() const { return *sim_; }

  // A consumer's own channel, subscribed now: before start() or runScenario().
  std::shared_ptr<sim::SimulationChannel> addChannel(const sim::ChannelOptions& options = {});

  // Records the session (INTERFACES.md) on the recorder's own channel, with the burr mounted now;
  // before start() or runScenario(). False with *error when it cannot start: the session runs
  // without it. options.onError hears of a failure later (disk full): drilling goes on.
  bool startRecording(recording::RecorderOptions options, const std::string& participant,
                      std::string* error = nullptr);
  // Ends the recording (files closed cleanly) while the session goes on. A new recording needs a
  // new engine: a recording always begins on the intact anatomy, so its replay stays exact.
  void stopRecording();
  recording::SessionRecorder* recorder() const { return recorder_.get(); }
  // The running or last recording's files, and its error ("" when it wrote everything).
  std::vector<std::string> recordedFiles() const;
  std::string recordingError() const { return recorder_ ? (recorder_->ok() ? "" : recorder_->lastError()) : lastError_; }

  // Runs the haptic loop in real time until stop(): io.input read every tick, stale input turns
  // the drill off, every tick's force to io.force.
  void start(RealTimeIo io);
  // Runs a scripted session on the haptic loop (scenario pacing) and returns when it ends.
  sim::ScenarioRunSummary runScenario(const sim::Scenario& scenario, sim::Pacing pacing);
  void stop();
  bool running() const { return thread_ != nullptr; }
  uint64_t ticks() const;
  double worstTickMicros() const;

  // Commands: queued to the haptic thread while it runs (applied between ticks), at once otherwise.
  void setBurr(const sim::Burr& burr);
  void setParameters(const sim::DrillParameters& parameters);
  void undoStroke();
  void reset();
  void note(sim::SimEventKind kind, double value = 0.0);
  const sim::DrillParameters& parameters() const { return params_; }

  // The anatomy as drilled (core/DrilledAnatomy.h, sim::MaterialGrid::removedMask): from an
  // occupancy of its grid (a front's displayed copy while the loop runs) or, with none, from the
  // simulation's own (only while the loop is not running).
  std::shared_ptr<Dataset> drilledAnatomy(const uint8_t* occupancy = nullptr) const;

 private:
  DrillEngine(std::shared_ptr<const Dataset> anatomy, std::unique_ptr<sim::DrillSimulation> sim,
              const sim::DrillParameters& parameters);
  // To the loop between ticks while it runs, else to the simulation at once.
  void send(const sim::SimulationCommand& command);

  std::shared_ptr<const Dataset> anatomy_;
  std::unique_ptr<sim::DrillSimulation> sim_;
  sim::DrillParameters params_;
  std::unique_ptr<sim::SimulationThread> thread_;
  std::shared_ptr<sim::SimulationChannel> recordChannel_;
  std::unique_ptr<recording::SessionRecorder> recorder_;
  std::vector<std::string> lastFiles_;
  std::string lastError_;
  bool fromCt_ = false;
};

}  // namespace fivrs::engine
