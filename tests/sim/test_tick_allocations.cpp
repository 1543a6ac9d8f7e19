// The haptic tick allocates nothing (ARCHITECTURE.md): every operator new and delete is counted on
// this thread while ticks and the simulation thread's commands run: strokes beginning and ending,
// cutting at full rate, burr changes, a critical-structure warning, undo and reset, a device that
// goes away, and a consumer that falls behind (full rings, values held back). Allocation during
// construction and subscription is allowed: that happens before the session starts.
#include <QtTest>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "DrillFixtures.h"
#include "sim/DrillSimulation.h"

namespace {
thread_local bool tCounting = false;
thread_local long tAllocations = 0;
thread_local long tFrees = 0;

void* countedAlloc(std::size_t n, std::size_t align = 0) {
  if (tCounting) ++tAllocations;
  void* p = align > alignof(std::max_align_t) ? std::aligned_alloc(align, (n + align - 1) / align * align)
                                              : std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  return p;
}
void countedFree(void* p) noexcept {
  if (!p) return;
  if (tCounting) ++tFrees;
  std::free(p);
}

// Counts what the code between construction and destruction allocates on this thread.
struct Counting {
  Counting() {
    tAllocations = tFrees = 0;
    tCounting = true;
  }
  ~Counting() { tCounting = false; }
};
}  // namespace

void* operator new(std::size_t n) { return countedAlloc(n); }
void* operator new[](std::size_t n) { return countedAlloc(n); }
void* operator new(std::size_t n, std::align_val_t a) { return countedAlloc(n, std::size_t(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return countedAlloc(n, std::size_t(a)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return countedAlloc(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return countedAlloc(n);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { countedFree(p); }
void operator delete[](void* p) noexcept { countedFree(p); }
void operator delete(void* p, std::size_t) noexcept { countedFree(p); }
void operator delete[](void* p, std::size_t) noexcept { countedFree(p); }
void operator delete(void* p, std::align_val_t) noexcept { countedFree(p); }
void operator delete[](void* p, std::align_val_t) noexcept { countedFree(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { countedFree(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { countedFree(p); }

using namespace fivrs;
using namespace fivrs::sim;

class TestTickAllocations : public QObject {
  Q_OBJECT
 private slots:
  void theCounterCounts() {
    long allocations = 0, frees = 0;
    {
      Counting c;
      auto* p = new int(3);
      delete p;
      std::vector<int> v(10);
      allocations = tAllocations;
      frees = tFrees;
    }
    QCOMPARE(allocations, 2L);
    QCOMPARE(frees, 1L);
  }

  void aSessionOfTicksAllocatesNothing() {
    // A 16 mm bone block with a critical bar beside the first stroke; small rings so that a consumer
    // that stalls for 36 ticks now and then makes the simulation hold values back.
    auto block = test::makeBlock(
        16.0, 0.2, [](double, double y, double z) { return y >= 10.5 && y <= 11.5 && z >= 6 && z <= 10; });
    DrillSimulation sim(*block);
    // The distance field is built on its own thread when the session starts (it allocates, and its
    // future is released on the tick that takes it up, once): not part of a warm tick.
    sim.waitForCriticalDistances();
    ChannelOptions small;
    // Undo and reset publish every voxel they give back at once: the rings and their hold-back
    // room must hold that burst (the defaults hold 1.3 M changes), so these two are larger.
    small.occupancyCapacity = 1 << 16;
    small.removalCapacity = 1 << 14;
    small.stateCapacity = 32;  // a 36-tick stall: 32 in the ring, 4 held back (room for 8)
    small.eventCapacity = 64;
    auto slow = std::make_shared<SimulationChannel>(small);
    auto fast = std::make_shared<SimulationChannel>();
    sim.subscribe(slow);
    sim.subscribe(fast);
    std::vector<OccupancyChange> occupancy(1 << 16);
    std::vector<VoxelRemoval> removals(1 << 14);
    std::vector<VoxelRestoration> restorations(1 << 14);
    std::vector<DrillState> states(1 << 12);
    std::vector<SimEvent> events(1 << 10);
    auto drain = [&](SimulationChannel& c) {  // a consumer; its buffers were allocated above
      while (c.occupancy()->popMany(occupancy.data(), occupancy.size())) {
      }
      while (c.removals()->popMany(removals.data(), removals.size())) {
      }
      while (c.restorations()->popMany(restorations.data(), restorations.size())) {
      }
      while (c.states()->popMany(states.data(), states.size())) {
      }
      while (c.events()->popMany(events.data(), events.size())) {
      }
    };

    std::size_t maxHeld = 0, warningEvents = 0;
    long allocations = 0, frees = 0;
    {
      Counting counting;
      int tick = 0;
      auto run = [&](int ticks, Vec3 from, Vec3 to, bool on, double speed = 1.0, bool connected = true) {
        for (int n = 0; n < ticks; ++n, ++tick) {
          const double f = ticks > 1 ? double(n) / (ticks - 1) : 1.0;
          const Vec3 tip{from[0] + (to[0] - from[0]) * f, from[1] + (to[1] - from[1]) * f,
                         from[2] + (to[2] - from[2]) * f};
          DrillInput in = test::inputAt(tip, {-1, 0, 0}, on, speed);
          in.commandDeviceConnected = connected;
          sim.step(in);
          maxHeld = std::max(maxHeld, slow->heldBack());
          drain(*fast);
          // The slow consumer stalls for 36 ticks out of every 144, then catches up.
          if ((tick / 36) % 4 != 1) drain(*slow);
        }
      };
      const double c = 8.0;
      run(300, {-3, c, c}, {6, c, c}, true);        // a stroke into the face x = 0
      run(50, {6, c, c}, {6, c, c}, false);         // drill off: the stroke ends
      sim.setBurr({2.0, BurrType::Diamond});        // a command between ticks
      run(300, {6, c, c}, {9.5, 3, c}, true, 0.6);  // a second stroke, towards the bar
      run(100, {9.5, 3, c}, {4, 3, c}, true);       // and away from it
      sim.undoLastStroke();
      run(100, {4, 3, c}, {2, 12, c}, true);  // cutting again after the undo
      sim.reset();
      sim.setBurr({6.0, BurrType::Cutting});
      run(200, {-4, 12, 12}, {5, 12, 12}, true);            // the biggest burr at full rate
      run(20, {5, 12, 12}, {5, 12, 12}, true, 1.0, false);  // the pedal goes away: drill stops
      run(30, {5, 12, 12}, {-4, 12, 12}, false);
      allocations = tAllocations;
      frees = tFrees;
    }
    drain(*slow);
    drain(*fast);
    warningEvents = sim.warningCount();
    // The run did what it says, so that zero allocations means something.
    QVERIFY2(sim.removalEvents() > 2000, qPrintable(QString::number(sim.removalEvents())));
    QVERIFY2(maxHeld > 0, "the slow consumer made the simulation hold values back");
    QVERIFY(warningEvents >= 1);
    QCOMPARE(sim.state().drillOn, false);
    QCOMPARE(sim.holdBackGrowths(), std::size_t(0));
    QVERIFY2(allocations == 0 && frees == 0,
             qPrintable(QString("%1 allocations and %2 frees on the haptic thread").arg(allocations).arg(frees)));
  }
};

QTEST_GUILESS_MAIN(TestTickAllocations)
#include "test_tick_allocations.moc"
