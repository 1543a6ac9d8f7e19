#pragma once
// The haptic loop: runs a DrillSimulation on its own thread at the configured rate (real time),
// or as fast as it can (headless runs), reading its input from a provider every tick and taking
// commands (burr, parameters, undo, reset) from other threads through a lock-free queue.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <thread>

#include "DrillSimulation.h"
#include "sim/streams/SpscRing.h"

namespace fivrs::sim {

struct SimulationCommand {
  // Unsubscribe detaches `channel` between ticks (a recording stopped while drilling goes on);
  // the channel says when it is detached (SimulationChannel::subscribed()).
  // Note publishes `event` (kind, value) at the simulation's time (session events: eye-tracker
  // calibration...).
  enum class Kind : uint8_t { SetBurr, SetParameters, UndoStroke, Reset, Unsubscribe, Note } kind = Kind::SetBurr;
  Burr burr;
  DrillParameters parameters;
  SimEvent event;
  std::shared_ptr<SimulationChannel> channel;
};

// Applies one command to the simulation: what the loop does between ticks, and what a front does
// directly while no loop runs.
void applyCommand(DrillSimulation& simulation, const SimulationCommand& command);

enum class Pacing { RealTime, AsFastAsPossible };

class SimulationThread {
 public:
  // Called on the simulation thread before each tick. Fills the device input (and may change
  // the mounted burr); returns false when the run is over.
  using InputProvider = std::function<bool(uint64_t tick, double time, DrillInput& input, Burr& burr)>;

  explicit SimulationThread(DrillSimulation& simulation);
  ~SimulationThread();
  SimulationThread(const SimulationThread&) = delete;
  SimulationThread& operator=(const SimulationThread&) = delete;

  void start(InputProvider provider, Pacing pacing);
  // Asks the loop to end after the current tick and joins it.
  void stop();
  // Joins a run whose provider ends by itself.
  void wait();
  bool running() const { return running_.load(); }

  // From one other thread (the GUI). Returns false when the queue is full (try again later).
  bool post(const SimulationCommand& command) { return commands_.push(command); }

  // Loop health, readable from any thread.
  uint64_t ticks() const { return ticks_.load(std::memory_order_relaxed); }
  double lastTickMicros() const { return lastTickMicros_.load(std::memory_order_relaxed); }
  double worstTickMicros() const { return worstTickMicros_.load(std::memory_order_relaxed); }
  // Ticks that started more than one period late (real time only).
  uint64_t lateTicks() const { return lateTicks_.load(std::memory_order_relaxed); }

 private:
  void run(InputProvider provider, Pacing pacing);
  void applyCommands();

  DrillSimulation& sim_;
  SpscRing<SimulationCommand> commands_{64};
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> stopRequested_{false};
  std::atomic<uint64_t> ticks_{0};
  std::atomic<double> lastTickMicros_{0.0};
  std::atomic<double> worstTickMicros_{0.0};
  std::atomic<uint64_t> lateTicks_{0};
};

}  // namespace fivrs::sim
