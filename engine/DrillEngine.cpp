#include "DrillEngine.h"

#include <chrono>
#include <new>
#include <stdexcept>
#include <thread>

#include "core/DrilledAnatomy.h"
#include "io/recording/RecordingMetadata.h"
#include "io/replay/ReplayCarving.h"
#include "sim/DrillSimulation.h"
#include "sim/SimulationThread.h"

namespace fivrs::engine {

std::unique_ptr<DrillEngine> DrillEngine::create(std::shared_ptr<const Dataset> anatomy,
                                                 const sim::DrillParameters& parameters, std::string* error,
                                                 const sim::CtMaterialTable* ctMaterials) {
  if (!anatomy) {
    if (error) *error = "open a data set with a segmentation, or a CT, first";
    return nullptr;
  }
  try {
    bool fromCt = false;
    if (!anatomy->hasSegments()) {
      // A plain CT: its densities are the material (sim/CtMaterials.h).
      anatomy = sim::drillableFromCt(*anatomy, ctMaterials ? *ctMaterials : sim::CtMaterialTable::defaults());
      fromCt = true;
    }
    auto sim = std::make_unique<sim::DrillSimulation>(*anatomy, parameters);
    std::unique_ptr<DrillEngine> engine(new DrillEngine(std::move(anatomy), std::move(sim), parameters));
    engine->fromCt_ = fromCt;
    return engine;
  } catch (const std::invalid_argument& e) {
    if (error) *error = "'" + anatomy->name + "' cannot be drilled: " + e.what();
  } catch (const std::bad_alloc&) {
    if (error) *error = "not enough memory to drill '" + anatomy->name + "'";
  }
  return nullptr;
}

DrillEngine::DrillEngine(std::shared_ptr<const Dataset> anatomy, std::unique_ptr<sim::DrillSimulation> sim,
                         const sim::DrillParameters& parameters)
    : anatomy_(std::move(anatomy)), sim_(std::move(sim)), params_(parameters) {}

DrillEngine::~DrillEngine() {
  stop();
  stopRecording();
}

std::shared_ptr<sim::SimulationChannel> DrillEngine::addChannel(const sim::ChannelOptions& options) {
  auto channel = std::make_shared<sim::SimulationChannel>(options);
  sim_->subscribe(channel);
  return channel;
}

bool DrillEngine::startRecording(recording::RecorderOptions options, const std::string& participant,
                                 std::string* error) {
  stopRecording();
  lastFiles_.clear();
  lastError_.clear();
  sim::ChannelOptions channel;
  channel.occupancy = false;  // the recorder keeps removals, not fractional occupancy
  recordChannel_ = addChannel(channel);
  if (!options.initialBurr) options.initialBurr = sim_->state().burrSpec;
  recorder_ = std::make_unique<recording::SessionRecorder>(
      options, recording::RecordingMetadata::fromDataset(*anatomy_, recording::anatomySha256(*anatomy_), participant),
      *recordChannel_);
  if (recorder_->start()) return true;
  if (error) *error = recorder_->lastError();
  return false;
}

void DrillEngine::stopRecording() {
  if (!recorder_) return;
  if (thread_ && recordChannel_->subscribed()) {
    sim::SimulationCommand c;
    c.kind = sim::SimulationCommand::Kind::Unsubscribe;
    c.channel = recordChannel_;
    send(c);
    // The loop applies commands between ticks: detached within a few milliseconds.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (recordChannel_->subscribed() && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  recorder_->stop();
  lastFiles_ = recorder_->files();
  lastError_ = recorder_->ok() ? std::string() : recorder_->lastError();
  recorder_.reset();
  recordChannel_.reset();
}

std::vector<std::string> DrillEngine::recordedFiles() const { return recorder_ ? recorder_->files() : lastFiles_; }

void DrillEngine::start(RealTimeIo io) {
  stop();
  thread_ = std::make_unique<sim::SimulationThread>(*sim_);
  const auto staleTicks = uint64_t(kStaleInputSeconds * params_.rateHz);
  thread_->start(
      [this, io = std::move(io), staleTicks, lastFresh = uint64_t(0)](uint64_t tick, double, sim::DrillInput& in,
                                                                       sim::Burr&) mutable {
        bool fresh = false;
        in = io.input ? io.input->read(&fresh) : sim::DrillInput{};
        if (fresh) lastFresh = tick;
        else if (tick - lastFresh > staleTicks) in.drillOn = false;
        if (io.force) io.force(sim_->state().force);
        return true;
      },
      sim::Pacing::RealTime);
}

sim::ScenarioRunSummary DrillEngine::runScenario(const sim::Scenario& scenario, sim::Pacing pacing) {
  stop();
  sim::ScenarioRunOptions run;
  run.pacing = pacing;
  return sim::runScenario(*sim_, scenario, run);
}

void DrillEngine::stop() {
  if (!thread_) return;
  thread_->stop();
  thread_.reset();
}

uint64_t DrillEngine::ticks() const { return thread_ ? thread_->ticks() : 0; }
double DrillEngine::worstTickMicros() const { return thread_ ? thread_->worstTickMicros() : 0.0; }

void DrillEngine::send(const sim::SimulationCommand& command) {
  if (!thread_) return sim::applyCommand(*sim_, command);
  // The queue holds many commands; a full one empties within a tick.
  while (!thread_->post(command)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

namespace {
sim::SimulationCommand command(sim::SimulationCommand::Kind kind) {
  sim::SimulationCommand c;
  c.kind = kind;
  return c;
}
}  // namespace

void DrillEngine::setBurr(const sim::Burr& burr) {
  sim::SimulationCommand c = command(sim::SimulationCommand::Kind::SetBurr);
  c.burr = burr;
  send(c);
}

void DrillEngine::setParameters(const sim::DrillParameters& parameters) {
  params_ = parameters;
  sim::SimulationCommand c = command(sim::SimulationCommand::Kind::SetParameters);
  c.parameters = parameters;
  send(c);
}

void DrillEngine::undoStroke() { send(command(sim::SimulationCommand::Kind::UndoStroke)); }
void DrillEngine::reset() { send(command(sim::SimulationCommand::Kind::Reset)); }

void DrillEngine::note(sim::SimEventKind kind, double value) {
  sim::SimulationCommand c = command(sim::SimulationCommand::Kind::Note);
  c.event.kind = kind;
  c.event.value = value;
  send(c);
}

bool DrillEngine::knowsCriticalStructures() const {
  for (const sim::SegmentMaterial& m : sim_->material().segments())
    if (m.critical) return true;
  return false;
}

std::shared_ptr<Dataset> DrillEngine::drilledAnatomy(const uint8_t* occupancy) const {
  if (!occupancy && thread_) return nullptr;  // the haptic thread owns the simulation's occupancy
  const std::vector<uint8_t> removed =
      occupancy ? sim_->material().removedMask(occupancy) : sim_->removedMask();
  return fivrs::drilledAnatomy(*anatomy_, removed);
}

}  // namespace fivrs::engine
