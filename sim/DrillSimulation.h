#pragma once
// One drilling session's physics, a tick at a time: device input in, proxy motion, material
// removal at a physical rate, force, shaft contact, critical-structure warnings, and every
// change published to the subscribed channels. Runs on one thread (SimulationThread, or a
// headless caller); it allocates nothing per tick once warm.
#include <future>
#include <memory>
#include <vector>

#include "BurrContact.h"
#include "CriticalDistanceField.h"
#include "CriticalProximity.h"
#include "sim/streams/DrillInput.h"
#include "DrillParameters.h"
#include "MaterialGrid.h"
#include "ShaftCollision.h"
#include "SimulationPublisher.h"
#include "StrokeHistory.h"
#include "ThermalModel.h"
#include "core/Dataset.h"

namespace fivrs::sim {

struct SegmentRemovalTotal {
  uint64_t voxels = 0;      // voxels that went from material to removed
  double volumeMm3 = 0.0;   // material removed, fractional voxels included
};

class DrillSimulation : private MaterialChangeSink {
 public:
  // Throws std::invalid_argument when the data set has nothing to drill (MaterialGrid).
  DrillSimulation(const Dataset& anatomy, const DrillParameters& params = {});

  // Before the first tick.
  void subscribe(std::shared_ptr<SimulationChannel> channel) { publisher_.subscribe(std::move(channel)); }
  // Between ticks only (SimulationThread's Unsubscribe command while it runs).
  void unsubscribe(const std::shared_ptr<SimulationChannel>& channel) { publisher_.unsubscribe(channel); }
  // Publishes an event of the session's at the current simulation time (between ticks).
  void note(SimEventKind kind, double value) { publishEvent(kind, -1, value); }
  void setBackpressure(Backpressure mode) { publisher_.setBackpressure(mode); }

  // One haptic tick (1 / rateHz seconds of simulation time).
  const DrillState& step(const DrillInput& input);

  // Commands, applied between ticks on the simulation's thread.
  void setBurr(const Burr& burr);
  void setParameters(const DrillParameters& params);
  // Gives back what the newest stroke removed; returns the voxels restored (0: nothing to undo).
  std::size_t undoLastStroke();
  // Gives back everything removed since the session started.
  std::size_t reset();
  // Blocks until the distance field (built in the background from the constructor on) is ready,
  // so that every tick's critical distances are known: headless runs call it before the first
  // tick, which makes their recordings the same from run to run.
  void waitForCriticalDistances();
  // The field, once built (null before): which segment each critical distance is of.
  const CriticalDistanceField* criticalDistanceField() const { return distances_.get(); }

  // Delivers everything held back (call once at the end of a run).
  void finish() { publisher_.drain(); }

  const DrillState& state() const { return state_; }
  const DrillParameters& parameters() const { return params_; }
  const MaterialGrid& material() const { return grid_; }
  const ThermalModel& thermal() const { return thermal_; }
  // Per segment, in segment-table order (net of undo and reset).
  std::vector<SegmentRemovalTotal> removedBySegment() const;
  double removedVolumeMm3() const;
  uint64_t removalEvents() const { return removalCount_; }
  std::size_t warningCount() const { return warnings_; }
  double maxForceN() const { return maxForce_; }
  std::size_t undoableStrokes() const { return strokes_.strokeCount(); }
  // Times publishing had to allocate because a consumer fell further behind than its ring and the
  // hold-back room (SimulationPublisher.h); 0 in a healthy session.
  std::size_t holdBackGrowths() const { return publisher_.holdBackGrowths(); }

  // What is removed now (MaterialGrid::removedMask of the current occupancy); the anatomy as
  // drilled is drilledAnatomy(anatomy, removedMask()) (core/DrilledAnatomy.h).
  std::vector<uint8_t> removedMask() const { return grid_.removedMask(grid_.occupancy()); }
  // The current occupancy as a uint8 volume on the anatomy grid (for the renderer / saving).
  std::shared_ptr<Volume> occupancyVolume() const;

 private:
  void occupancyChanged(std::size_t voxel, const Index3& ijk, uint8_t before, uint8_t after) override;
  void publishEvent(SimEventKind kind, int segment = -1, double value = 0.0);
  void updateDrillSwitch(const DrillInput& input);
  void updateWarnings();
  void updateCriticalDistances(const Vec3& proxy);
  Vec3 distanceFixtureForce(const Vec3& proxy) const;  // grid frame
  void updateHeat(const DrillInput& input, const Vec3& proxy, bool cutting);
  bool restoreVoxel(std::size_t voxel, uint8_t occupancy);

  DrillParameters params_;
  MaterialGrid grid_;
  BurrContact contact_;
  ShaftCollision shaft_;
  CriticalProximity proximity_;
  StrokeHistory strokes_;
  ThermalModel thermal_;
  SimulationPublisher publisher_;

  DrillState state_;
  uint64_t tick_ = 0;
  bool started_ = false;
  bool deviceConnected_ = true;
  bool clutch_ = false;
  bool irrigation_ = false;
  Vec3 lastGoalGrid_{0, 0, 0};
  MoveResult lastMove_;
  uint64_t removalCount_ = 0;
  std::vector<SegmentRemovalTotal> removed_;
  std::vector<int64_t> removedUnits_;      // per segment, 1/255 voxel units
  std::vector<double> criticalDistance_;   // per segment, this tick
  std::vector<uint8_t> warningActive_;     // per segment
  std::vector<uint8_t> violatedThisStroke_;
  std::size_t warnings_ = 0;
  double maxForce_ = 0.0;
  // Last: destroyed first, so that a build still running finishes before grid_ goes away.
  std::unique_ptr<const CriticalDistanceField> distances_;
  std::future<std::unique_ptr<const CriticalDistanceField>> distanceBuild_;
};

}  // namespace fivrs::sim
