#include "SimulationPublisher.h"

#include <chrono>
#include <thread>

namespace fivrs::sim {

namespace {
// A quarter of the ring: room to hold back while the consumer catches up, allocated now.
template <typename T> std::size_t holdBackRoom(const SpscRing<T>* ring) { return ring ? ring->capacity() / 4 : 0; }
}  // namespace

SimulationPublisher::Subscriber::Subscriber(std::shared_ptr<SimulationChannel> c)
    : channel(std::move(c)),
      occupancy(holdBackRoom(channel->occupancy())),
      removals(holdBackRoom(channel->removals())),
      restorations(holdBackRoom(channel->restorations())),
      states(holdBackRoom(channel->states())),
      events(holdBackRoom(channel->events())) {}

void SimulationPublisher::subscribe(std::shared_ptr<SimulationChannel> channel) {
  if (!channel) return;
  anyOccupancy_ = anyOccupancy_ || channel->occupancy();
  channel->setSubscribed(true);
  subscribers_.emplace_back(std::move(channel));
}

std::size_t SimulationPublisher::holdBackGrowths() const {
  std::size_t n = 0;
  for (const Subscriber& s : subscribers_) n += s.growths();
  return n;
}

void SimulationPublisher::unsubscribe(const std::shared_ptr<SimulationChannel>& channel) {
  for (auto s = subscribers_.begin(); s != subscribers_.end(); ++s) {
    if (s->channel != channel) continue;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(50);
    while (s->held() && std::chrono::steady_clock::now() < deadline) {
      retry(channel->occupancy(), s->occupancy);
      retry(channel->removals(), s->removals);
      retry(channel->restorations(), s->restorations);
      retry(channel->states(), s->states);
      retry(channel->events(), s->events);
      std::this_thread::yield();
    }
    channel->setHeldBack(s->held());
    subscribers_.erase(s);
    break;
  }
  anyOccupancy_ = false;
  for (const Subscriber& s : subscribers_) anyOccupancy_ = anyOccupancy_ || s.channel->occupancy();
  if (channel) channel->setSubscribed(false);
}

template <typename T> bool SimulationPublisher::retry(SpscRing<T>* ring, HoldBackQueue<T>& held) {
  while (!held.empty()) {
    if (!ring->push(held.front())) return false;
    held.popFront();
  }
  return true;
}

template <typename T>
void SimulationPublisher::put(Subscriber& s, SpscRing<T>* ring, HoldBackQueue<T>& held, const T& v) {
  if (!ring) return;
  if (held.empty() && ring->push(v)) return;
  if (mode_ == Backpressure::Wait) {
    while (!retry(ring, held)) std::this_thread::yield();
    while (!ring->push(v)) std::this_thread::yield();
    return;
  }
  held.pushBack(v);
  s.channel->setHeldBack(s.held());
}

void SimulationPublisher::publish(const OccupancyChange& v) {
  for (Subscriber& s : subscribers_) put(s, s.channel->occupancy(), s.occupancy, v);
}
void SimulationPublisher::publish(const VoxelRemoval& v) {
  for (Subscriber& s : subscribers_) put(s, s.channel->removals(), s.removals, v);
}
void SimulationPublisher::publish(const VoxelRestoration& v) {
  for (Subscriber& s : subscribers_) put(s, s.channel->restorations(), s.restorations, v);
}
void SimulationPublisher::publish(const DrillState& v) {
  for (Subscriber& s : subscribers_) put(s, s.channel->states(), s.states, v);
}
void SimulationPublisher::publish(const SimEvent& v) {
  for (Subscriber& s : subscribers_) put(s, s.channel->events(), s.events, v);
}

void SimulationPublisher::flush() {
  for (Subscriber& s : subscribers_) {
    if (!s.held()) continue;
    retry(s.channel->occupancy(), s.occupancy);
    retry(s.channel->removals(), s.removals);
    retry(s.channel->restorations(), s.restorations);
    retry(s.channel->states(), s.states);
    retry(s.channel->events(), s.events);
    s.channel->setHeldBack(s.held());
  }
}

void SimulationPublisher::drain() {
  for (;;) {
    flush();
    bool any = false;
    for (const Subscriber& s : subscribers_) any = any || s.held();
    if (!any) return;
    std::this_thread::yield();
  }
}

}  // namespace fivrs::sim
