#include "SimulationThread.h"

#include <chrono>

namespace fivrs::sim {

SimulationThread::SimulationThread(DrillSimulation& simulation) : sim_(simulation) {}

SimulationThread::~SimulationThread() { stop(); }

void SimulationThread::start(InputProvider provider, Pacing pacing) {
  stop();
  stopRequested_ = false;
  running_ = true;
  sim_.setBackpressure(pacing == Pacing::RealTime ? Backpressure::HoldBack : Backpressure::Wait);
  thread_ = std::thread([this, provider = std::move(provider), pacing]() mutable { run(std::move(provider), pacing); });
}

void SimulationThread::stop() {
  stopRequested_ = true;
  wait();
}

void SimulationThread::wait() {
  if (thread_.joinable()) thread_.join();
}

void applyCommand(DrillSimulation& sim, const SimulationCommand& c) {
  switch (c.kind) {
    case SimulationCommand::Kind::SetBurr: sim.setBurr(c.burr); break;
    case SimulationCommand::Kind::SetParameters: sim.setParameters(c.parameters); break;
    case SimulationCommand::Kind::UndoStroke: sim.undoLastStroke(); break;
    case SimulationCommand::Kind::Reset: sim.reset(); break;
    case SimulationCommand::Kind::Unsubscribe: sim.unsubscribe(c.channel); break;
    case SimulationCommand::Kind::Note: sim.note(c.event.kind, c.event.value); break;
  }
}

void SimulationThread::applyCommands() {
  SimulationCommand c;
  while (commands_.pop(c)) applyCommand(sim_, c);
}

void SimulationThread::run(InputProvider provider, Pacing pacing) {
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / sim_.parameters().rateHz));
  const auto begin = Clock::now();
  uint64_t tick = 0;
  DrillInput input;
  while (!stopRequested_.load(std::memory_order_relaxed)) {
    const auto due = begin + period * tick;
    if (pacing == Pacing::RealTime) {
      const auto now = Clock::now();
      if (now < due) std::this_thread::sleep_until(due);
      else if (now - due > period) lateTicks_.fetch_add(1, std::memory_order_relaxed);
    }
    const auto t0 = Clock::now();
    applyCommands();
    Burr burr = sim_.state().burrSpec;
    const double time = double(tick) / sim_.parameters().rateHz;
    if (!provider(tick, time, input, burr)) break;
    sim_.setBurr(burr);
    sim_.step(input);
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    lastTickMicros_.store(us, std::memory_order_relaxed);
    if (us > worstTickMicros_.load(std::memory_order_relaxed)) worstTickMicros_.store(us, std::memory_order_relaxed);
    ticks_.store(++tick, std::memory_order_relaxed);
  }
  sim_.finish();
  running_ = false;
}

}  // namespace fivrs::sim
