#include "SyntheticSession.h"

#include <chrono>
#include <cmath>
#include <random>
#include <thread>

namespace fivrs::rectest {

namespace {

sim::Quat normalised(sim::Quat q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= n;
  return q;
}

template <typename T> bool pushOne(sim::SpscRing<T>* ring, const T& value, double stallSeconds) {
  if (!ring) return true;
  if (ring->push(value)) return true;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(stallSeconds);
  while (!ring->push(value)) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

}  // namespace

recording::RecordingMetadata SyntheticSession::metadata() {
  recording::RecordingMetadata m;
  m.participant = "P-017";
  m.anatomy = "block.seg.nrrd";
  m.anatomySha256 = std::string(64, 'a');
  m.geometry.dims = {300, 300, 300};
  m.geometry.spacing = {0.1, 0.1, 0.1};
  m.geometry.origin = {-15.0, -15.0, -15.0};
  m.segments = {{1, 0, "Bone", {0.9, 0.85, 0.7}, false}, {2, 0, "Facial nerve", {1.0, 1.0, 0.0}, true}};
  return m;
}

SyntheticSession SyntheticSession::make(const SyntheticOptions& o) {
  SyntheticSession s;
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_int_distribution<int> offset(-20, 20);
  const auto ticks = static_cast<uint64_t>(std::llround(o.seconds * o.rateHz));
  const auto burstTicks = static_cast<uint64_t>(std::max(1.0, std::round(o.burstEvery * o.rateHz)));
  uint64_t eventIndex = 0;
  bool warned = false;
  for (uint64_t n = 0; n < ticks; ++n) {
    const double t = static_cast<double>(n) / o.rateHz;
    s.removalStart.push_back(s.removals.size());
    s.restorationStart.push_back(s.restorations.size());
    s.eventStart.push_back(s.events.size());

    sim::DrillState st;
    st.tick = n;
    st.time = t;
    // A slow Lissajous path with the jitter of a real haptic device (~10 um, ~0.05 N).
    st.goal.position = {5 * std::sin(0.5 * t) + 0.01 * noise(rng), 5 * std::cos(0.3 * t) + 0.01 * noise(rng),
                        3 * std::sin(0.7 * t) + 0.01 * noise(rng)};
    st.goal.rotation = normalised({0.1 * std::sin(0.2 * t), 0.1 * std::cos(0.25 * t), 0.05, 1.0});
    st.burr = st.goal;
    st.burr.position[0] -= 0.2 * (1 + std::sin(3 * t));
    st.force = {0.8 * std::sin(2 * t) + 0.05 * noise(rng), 0.3 + 0.05 * noise(rng), 0.05 * noise(rng)};
    st.torque = {0.001 * noise(rng), 0.002 * noise(rng), 0.0};
    st.drillOn = t >= 0.5;
    st.speed = st.drillOn ? 1.0 : 0.0;
    st.burrSpec = t >= o.burrChangeAt ? sim::Burr{2.0, sim::BurrType::Diamond} : sim::Burr{4.0, sim::BurrType::Cutting};
    s.states.push_back(st);

    if (n == static_cast<uint64_t>(0.5 * o.rateHz)) s.events.push_back({t, sim::SimEventKind::DrillOn, -1, 0.0, st.burrSpec});
    if (std::fabs(t - o.burrChangeAt) < 0.5 / o.rateHz)
      s.events.push_back({t, sim::SimEventKind::BurrChange, -1, 0.0, st.burrSpec});
    // A warning every 7 s for 2 s, about the facial nerve.
    const bool warn = std::fmod(t, 7.0) >= 5.0;
    if (warn != warned) {
      s.events.push_back({t, warn ? sim::SimEventKind::WarningEnter : sim::SimEventKind::WarningLeave, 1, 1.25, st.burrSpec});
      warned = warn;
    }
    if (st.drillOn && n % burstTicks == 0) {
      const int ci = 150 + static_cast<int>(st.burr.position[0] * 10), cj = 150 + static_cast<int>(st.burr.position[1] * 10),
                ck = 150 + static_cast<int>(st.burr.position[2] * 10);
      for (int b = 0; b < o.burstSize; ++b) {
        sim::VoxelRemoval r;
        r.time = t;
        r.i = ci + offset(rng);
        r.j = cj + offset(rng);
        r.k = ck + offset(rng);
        r.label = (b % 50 == 0) ? 2 : 1;
        r.layer = 0;
        r.segmentIndex = r.label - 1;
        r.eventIndex = eventIndex++;
        s.removals.push_back(r);
      }
    }
    if (std::fabs(t - o.undoAt) < 0.5 / o.rateHz && s.removals.size() >= 500) {
      for (std::size_t q = s.removals.size() - 500; q < s.removals.size(); ++q) {
        const sim::VoxelRemoval& r = s.removals[q];
        s.restorations.push_back({t, r.i, r.j, r.k, r.label, r.layer, static_cast<uint64_t>(s.removals.size())});
      }
      s.events.push_back({t, sim::SimEventKind::StrokeUndone, -1, 500.0, st.burrSpec});
    }
  }
  s.removalStart.push_back(s.removals.size());
  s.restorationStart.push_back(s.restorations.size());
  s.eventStart.push_back(s.events.size());
  return s;
}

bool SyntheticSession::push(sim::SimulationChannel& channel, bool realtime, double stallSeconds) const {
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t n = 0; n < states.size(); ++n) {
    if (realtime) std::this_thread::sleep_until(start + std::chrono::duration<double>(states[n].time));
    for (std::size_t q = removalStart[n]; q < removalStart[n + 1]; ++q)
      if (!pushOne(channel.removals(), removals[q], stallSeconds)) return false;
    for (std::size_t q = restorationStart[n]; q < restorationStart[n + 1]; ++q)
      if (!pushOne(channel.restorations(), restorations[q], stallSeconds)) return false;
    for (std::size_t q = eventStart[n]; q < eventStart[n + 1]; ++q)
      if (!pushOne(channel.events(), events[q], stallSeconds)) return false;
    if (!pushOne(channel.states(), states[n], stallSeconds)) return false;
  }
  return true;
}

}  // namespace fivrs::rectest
