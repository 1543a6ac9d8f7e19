// The recording benchmarks' input: 20 s of the real simulation, captured once, replayed into
// the recorder's channel tick by tick.
#include "RecordBench.h"
#include "engine/DrillEngine.h"
#include "sim/DrillFixtures.h"

namespace fivrs::bench::record {
namespace {

// A 20 mm bone cube at 0.1 mm (8 M voxels) with a facial-nerve bar 1.5 mm under the top face.
std::shared_ptr<Dataset> boneBlock() {
  return test::makeBlock(20.0, 0.1, [](double, double y, double z) { return std::hypot(y - 9.0, z - 18.4) < 0.6; });
}

// Strokes back and forth along x over the top face (z = 20) at 6 mm/s, 0.5 mm deep, stepping
// over in y; a 1 s pause with the drill off and lifted at 12 s; ~10 um / 0.01 rad device jitter.
sim::DrillInput strokeInput(double t, std::mt19937& rng) {
  std::normal_distribution<double> jitter(0.0, 1.0);
  const double r = 2.0, top = 20.0, depth = 0.5, v = 6.0, x0 = 3.0, x1 = 17.0;
  const double strokeTime = (x1 - x0) / v;
  sim::DrillInput in;
  Vec3 tip{x0, 3.0, top + r + 1.0};
  const bool pause = t >= 12.0 && t < 13.0;
  in.drillOn = t >= 0.5 && !pause;
  in.speed = in.drillOn ? 1.0 : 0.0;
  if (t >= 0.5) {
    const double s = (t - 0.5) / strokeTime;
    const int stroke = static_cast<int>(s);
    const double u = s - stroke;
    tip[0] = stroke % 2 == 0 ? x0 + (x1 - x0) * u : x1 - (x1 - x0) * u;
    tip[1] = 3.0 + 1.5 * std::fmod(stroke + u, 9.0);
    tip[2] = pause ? top + r + 1.0 : top + r - depth - 0.25 * (stroke / 9);
  }
  for (double& c : tip) c += 0.01 * jitter(rng);
  const Vec3 axis{0.25 + 0.01 * jitter(rng), 0.1 + 0.01 * jitter(rng), 1.0};
  in.goal = sim::Pose::fromTipAndAxis(tip, axis);
  return in;
}


}  // namespace

const Capture& capture() {
  static const Capture c = [] {
    Capture out;
    out.seconds = 20.0;
    const auto block = boneBlock();
    out.meta = recording::RecordingMetadata::fromDataset(*block, std::string(64, '0'), "bench");
    // The engine every front starts, stepped here tick by tick on this thread (not its haptic
    // loop) so that each tick's removals and events are attributed to it exactly.
    std::string error;
    auto engine = engine::DrillEngine::create(block, {}, &error);
    if (!engine) throw std::runtime_error("bench anatomy: " + error);
    engine->setBurr({4.0, sim::BurrType::Cutting});
    sim::ChannelOptions co;
    co.occupancy = false;
    const auto channel = engine->addChannel(co);
    sim::DrillSimulation& simulation = engine->simulation();
    std::mt19937 rng(11);
    const int ticks = static_cast<int>(std::lround(out.seconds * 1000.0));
    auto take = [&] {
      sim::VoxelRemoval r;
      while (channel->removals()->pop(r)) out.removals.push_back(r);
      sim::SimEvent e;
      while (channel->events()->pop(e)) out.events.push_back(e);
      sim::DrillState s;
      while (channel->states()->pop(s)) out.states.push_back(s);
      sim::VoxelRestoration q;
      while (channel->restorations()->pop(q)) {
      }
    };
    for (int n = 0; n < ticks; ++n) {
      out.removalStart.push_back(out.removals.size());
      out.eventStart.push_back(out.events.size());
      simulation.step(strokeInput(n / 1000.0, rng));
      take();
    }
    simulation.finish();
    take();
    out.removalStart.push_back(out.removals.size());
    out.eventStart.push_back(out.events.size());
    out.states.resize(std::min<std::size_t>(out.states.size(), ticks));
    return out;
  }();
  return c;
}

// Pushes `cycles` repetitions of the capture, in tick order (removals and events of a tick, then
// its state, as the haptic thread publishes), `speed` times real time (0: as fast as the rings
// take them). A full ring is waited on; the waits are counted.

ProducerResult produce(sim::SimulationChannel& channel, const Capture& c, int cycles, double speed,
                       Clock::time_point start) {
  ProducerResult res;
  const double cpu0 = threadCpu();
  auto put = [&](auto* ring, const auto& value) {
    if (ring->push(value)) return;
    ++res.waits;
    const auto t0 = Clock::now();
    while (!ring->push(value)) std::this_thread::sleep_for(std::chrono::microseconds(200));
    res.waitSeconds += seconds(Clock::now() - t0);
  };
  const std::size_t ticks = c.states.size();
  const uint64_t removalsPerCycle = c.removals.size();
  std::this_thread::sleep_until(start);
  for (int cycle = 0; cycle < cycles; ++cycle) {
    const double t0 = cycle * c.seconds;
    for (std::size_t n = 0; n < ticks; ++n) {
      sim::DrillState s = c.states[n];
      s.time += t0;
      s.tick += static_cast<uint64_t>(cycle) * ticks;
      if (speed > 0) {
        const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s.time / speed));
        // Faster than real time: wake up once per millisecond and push what is due.
        if (Clock::now() < due) std::this_thread::sleep_until(speed > 1 ? due + std::chrono::milliseconds(1) : due);
      }
      for (std::size_t q = c.removalStart[n]; q < c.removalStart[n + 1]; ++q) {
        sim::VoxelRemoval r = c.removals[q];
        r.time += t0;
        r.eventIndex += static_cast<uint64_t>(cycle) * removalsPerCycle;
        put(channel.removals(), r);
        ++res.removals;
      }
      for (std::size_t q = c.eventStart[n]; q < c.eventStart[n + 1]; ++q) {
        sim::SimEvent e = c.events[q];
        e.time += t0;
        put(channel.events(), e);
        ++res.events;
      }
      put(channel.states(), s);
      ++res.states;
    }
  }
  res.wall = seconds(Clock::now() - start);
  res.cpu = threadCpu() - cpu0;
  return res;
}


}  // namespace fivrs::bench::record
