#pragma once
// Fans the simulation's outputs out to every subscribed channel. A full ring never blocks the
// haptic thread in real time: the value is held back (in order) and delivered on a later tick.
// Headless runs faster than real time instead wait for the consumer, so nothing piles up.
// The hold-back room (a quarter of each ring) is allocated on subscribe(): publishing allocates
// nothing unless a consumer falls further behind than its ring and that room together.
#include <memory>
#include <vector>

#include "HoldBackQueue.h"
#include "sim/streams/SimulationChannel.h"

namespace fivrs::sim {

enum class Backpressure { HoldBack, Wait };

class SimulationPublisher {
 public:
  void subscribe(std::shared_ptr<SimulationChannel> channel);
  // Hands the channel what was held back for it (waiting at most ~50 ms for its consumer), then
  // stops publishing to it; the channel's subscribed() turns false.
  void unsubscribe(const std::shared_ptr<SimulationChannel>& channel);
  void setBackpressure(Backpressure mode) { mode_ = mode; }
  bool hasOccupancySubscribers() const { return anyOccupancy_; }
  // Times a hold-back had to grow (an allocation on the haptic thread) over all subscribers.
  std::size_t holdBackGrowths() const;

  void publish(const OccupancyChange& v);
  void publish(const VoxelRemoval& v);
  void publish(const VoxelRestoration& v);
  void publish(const DrillState& v);
  void publish(const SimEvent& v);
  // Retries what was held back (called once per tick).
  void flush();
  // Waits until everything held back is in the rings (end of a run).
  void drain();

 private:
  struct Subscriber {
    explicit Subscriber(std::shared_ptr<SimulationChannel> c);
    std::shared_ptr<SimulationChannel> channel;
    HoldBackQueue<OccupancyChange> occupancy;
    HoldBackQueue<VoxelRemoval> removals;
    HoldBackQueue<VoxelRestoration> restorations;
    HoldBackQueue<DrillState> states;
    HoldBackQueue<SimEvent> events;
    std::size_t held() const {
      return occupancy.size() + removals.size() + restorations.size() + states.size() + events.size();
    }
    std::size_t growths() const {
      return occupancy.growths() + removals.growths() + restorations.growths() + states.growths() + events.growths();
    }
  };
  template <typename T> void put(Subscriber& s, SpscRing<T>* ring, HoldBackQueue<T>& held, const T& v);
  template <typename T> static bool retry(SpscRing<T>* ring, HoldBackQueue<T>& held);
  std::vector<Subscriber> subscribers_;
  Backpressure mode_ = Backpressure::HoldBack;
  bool anyOccupancy_ = false;
};

}  // namespace fivrs::sim
