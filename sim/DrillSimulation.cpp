#include "DrillSimulation.h"

#include "BoneDensity.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace fivrs::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
double length(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
Vec3 scaled(const Vec3& v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }
Vec3 plus(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 clampedTo(const Vec3& v, double maxLength) {
  const double l = length(v);
  return l > maxLength && l > 0 ? scaled(v, maxLength / l) : v;
}
}  // namespace

DrillSimulation::DrillSimulation(const Dataset& anatomy, const DrillParameters& params)
    : params_(params),
      grid_(anatomy),
      contact_(grid_),
      shaft_(grid_, params),
      proximity_(grid_),
      strokes_(grid_.voxelCount(), params.maxUndoStrokes, params.undoEntryCapacity),
      thermal_(grid_, params.thermal, DrillState::kMaxCriticalDistances) {
  const std::size_t n = grid_.segments().size();
  removed_.assign(n, {});
  removedUnits_.assign(n, 0);
  criticalDistance_.assign(n, 1e9);
  warningActive_.assign(n, 0);
  violatedThisStroke_.assign(n, 0);
  contact_.setProtectCritical(params_.virtualFixture);
  grid_.setDensityScale(densityHardnessScale(anatomy, grid_));
  contact_.setDensityHardness(params_.hardnessFromCt);
  state_.burrSpec = contact_.burr();
  std::size_t critical = 0;
  for (const SegmentMaterial& m : grid_.segments()) critical += m.critical;
  state_.criticalDistanceCount = uint8_t(std::min(critical, DrillState::kMaxCriticalDistances));
  std::fill(std::begin(state_.criticalDistanceMm), std::end(state_.criticalDistanceMm),
            std::numeric_limits<float>::infinity());
  state_.burrTemperatureC = float(params_.thermal.bodyC);
  std::fill(std::begin(state_.criticalTemperatureC), std::end(state_.criticalTemperatureC), float(params_.thermal.bodyC));
  // Up to a second on a large anatomy: drilling starts meanwhile, with the warnings of
  // CriticalProximity, and the distances arrive when it is done.
  distanceBuild_ = std::async(std::launch::async, [this] {
    return std::unique_ptr<const CriticalDistanceField>(new CriticalDistanceField(grid_));
  });
}

void DrillSimulation::waitForCriticalDistances() {
  if (!distances_ && distanceBuild_.valid()) distances_ = distanceBuild_.get();
}

Vec3 DrillSimulation::distanceFixtureForce(const Vec3& proxy) const {
  Vec3 f{0, 0, 0};
  if (params_.distanceFixtureMm <= 0 || !distances_) return f;
  const double radius = contact_.burr().radiusMm();
  for (std::size_t t = 0; t < distances_->segments().size(); ++t) {
    const CriticalDistanceField::Nearest n = distances_->nearest(t, proxy, radius);
    if (!(n.distanceMm < params_.distanceFixtureMm)) continue;
    const Vec3 away = minus(proxy, n.point);
    const double l = length(away);
    if (l < 1e-9) continue;  // the burr centre on a voxel centre: no direction to push in
    f = plus(f, scaled(away, params_.distanceFixtureStiffnessNPerMm * (params_.distanceFixtureMm - n.distanceMm) / l));
  }
  return f;
}

void DrillSimulation::updateCriticalDistances(const Vec3& proxy) {
  if (!distances_) {
    if (!distanceBuild_.valid() || distanceBuild_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
      return;
    distances_ = distanceBuild_.get();
  }
  const int t = distances_->distances(proxy, contact_.burr().radiusMm(), state_.criticalDistanceMm);
  // Beyond the warning reach CriticalProximity knows no nearest structure; the field always does.
  if (t >= 0 && state_.nearestCriticalSegment < 0) {
    state_.nearestCriticalSegment = distances_->segments()[std::size_t(t)];
    state_.nearestCriticalMm = state_.criticalDistanceMm[t];
  }
}

void DrillSimulation::setBurr(const Burr& burr) {
  if (burr == contact_.burr()) return;
  contact_.setBurr(burr);
  state_.burrSpec = burr;
  if (started_) publishEvent(SimEventKind::BurrChange);
}

void DrillSimulation::setParameters(const DrillParameters& params) {
  params_ = params;
  shaft_.setParameters(params);
  contact_.setProtectCritical(params.virtualFixture);
  contact_.setDensityHardness(params.hardnessFromCt);
  thermal_.setParameters(params.thermal);
}

void DrillSimulation::updateHeat(const DrillInput& input, const Vec3& proxy, bool cutting) {
  if (input.irrigation != irrigation_) {
    irrigation_ = input.irrigation;
    publishEvent(irrigation_ ? SimEventKind::IrrigationOn : SimEventKind::IrrigationOff);
  }
  state_.irrigation = irrigation_;
  // Friction heats only while the spinning burr presses on material.
  thermal_.advance(1.0 / params_.rateHz, proxy, contact_.burr().radiusMm(), cutting ? state_.cuttingForceN : 0.0,
                   state_.speed, irrigation_);
  state_.burrTemperatureC = float(thermal_.burrC());
  for (std::size_t t = 0; t < thermal_.structureCount(); ++t) state_.criticalTemperatureC[t] = float(thermal_.structureC(t));
  for (int t : thermal_.warningsEntered())
    publishEvent(SimEventKind::HeatWarningEnter, thermal_.structureSegment(std::size_t(t)), thermal_.structureC(std::size_t(t)));
  for (int t : thermal_.warningsLeft())
    publishEvent(SimEventKind::HeatWarningLeave, thermal_.structureSegment(std::size_t(t)), thermal_.structureC(std::size_t(t)));
}

void DrillSimulation::publishEvent(SimEventKind kind, int segment, double value) {
  SimEvent e;
  e.time = state_.time;
  e.kind = kind;
  e.segmentIndex = segment;
  e.value = value;
  e.burr = contact_.burr();
  publisher_.publish(e);
}

void DrillSimulation::occupancyChanged(std::size_t voxel, const Index3& ijk, uint8_t before, uint8_t after) {
  strokes_.recordChange(voxel, before);
  if (publisher_.hasOccupancySubscribers()) publisher_.publish(OccupancyChange{uint32_t(voxel), after});
  const int seg = grid_.segmentCodes()[voxel] - 1;
  if (seg < 0) return;
  removedUnits_[seg] += int(before) - int(after);
  if (before >= MaterialGrid::kSolidThreshold && after < MaterialGrid::kSolidThreshold) {
    const SegmentMaterial& m = grid_.segments()[seg];
    publisher_.publish(VoxelRemoval{state_.time, ijk[0], ijk[1], ijk[2], m.labelValue, m.layer, seg, removalCount_++});
    ++removed_[seg].voxels;
    if (m.critical && !violatedThisStroke_[seg]) {
      violatedThisStroke_[seg] = 1;
      publishEvent(SimEventKind::CriticalViolation, seg);
    }
  }
}

void DrillSimulation::updateDrillSwitch(const DrillInput& input) {
  if (input.commandDeviceConnected != deviceConnected_) {
    deviceConnected_ = input.commandDeviceConnected;
    publishEvent(deviceConnected_ ? SimEventKind::DeviceConnected : SimEventKind::DeviceDisconnected);
  }
  // Safety: a drill whose command device went away stops in this very tick (and a pause too).
  const bool on = input.drillOn && deviceConnected_ && !params_.paused;
  if (on != state_.drillOn) {
    state_.drillOn = on;
    publishEvent(on ? SimEventKind::DrillOn : SimEventKind::DrillOff);
    if (on) {
      strokes_.beginStroke();
      std::fill(violatedThisStroke_.begin(), violatedThisStroke_.end(), 0);
    } else {
      strokes_.endStroke();
    }
  }
  if (input.clutch != clutch_) {
    clutch_ = input.clutch;
    publishEvent(clutch_ ? SimEventKind::ClutchOn : SimEventKind::ClutchOff);
  }
  state_.speed = on ? std::clamp(input.speed, 0.0, 1.0) : 0.0;
}

const DrillState& DrillSimulation::step(const DrillInput& input) {
  const double dt = 1.0 / params_.rateHz;
  state_.tick = tick_;
  state_.time = double(tick_) * dt;
  publisher_.flush();
  if (!started_) publishEvent(SimEventKind::BurrChange);  // the burr the session starts with
  updateDrillSwitch(input);

  const Vec3 goal = grid_.lpsToGrid(input.goal.position);
  Vec3 axis = grid_.lpsVectorToGrid(input.goal.axis());
  const double al = length(axis);
  axis = al > 1e-12 ? scaled(axis, 1.0 / al) : Vec3{0, 0, 1};
  if (!started_) {
    contact_.placeProxy(goal);
    lastGoalGrid_ = goal;
    started_ = true;
  }

  // Cutting: the harder the trainee pushes (spring force, up to the reference force) and the
  // faster the drill turns, the more volume per second; nothing when the drill is off.
  const double k = params_.stiffnessNPerMm;
  const double lag = length(minus(goal, contact_.proxy()));
  const double push = std::min(k * lag, params_.maxForceN);
  bool cut = false;
  if (state_.drillOn && state_.speed > 0 && lag > 0) {
    cut = true;
    const double rate = nominalRemovalRateMm3PerS(contact_.burr()) * state_.speed *
                        std::min(1.0, push / params_.referenceForceN);
    contact_.cutToward(goal, rate * dt, *this);
  }
  // A cut that cleared its step has moved the burr this tick; the next tick moves and gathers
  // again (one pass over the shell per tick keeps the tick time flat).
  const bool advanced = cut && contact_.lastCutAdvanced();
  const MoveResult move = advanced ? lastMove_ : contact_.moveToward(goal);
  lastMove_ = move;
  const Vec3 proxy = contact_.proxy();

  // Force: spring to the proxy, damping of the motion into the surface, shaft, vibration.
  Vec3 contactForce = scaled(minus(proxy, goal), k);
  if (move.blocked) {
    const Vec3 v = scaled(minus(goal, lastGoalGrid_), 1.0 / dt);
    const double into = v[0] * move.normal[0] + v[1] * move.normal[1] + v[2] * move.normal[2];
    if (into < 0) contactForce = plus(contactForce, scaled(move.normal, -params_.dampingNsPerMm * into));
  }
  contactForce = clampedTo(contactForce, params_.maxForceN);
  const ShaftContact shaft = shaft_.evaluate(proxy, axis, contact_.burr().radiusMm());
  Vec3 total = plus(contactForce, shaft.force);
  if (state_.drillOn && state_.speed > 0) {
    const Vec3& dir = move.blocked ? move.normal : axis;
    const double a = params_.vibrationAmplitudeN * state_.speed *
                     std::sin(2 * kPi * params_.vibrationFrequencyHz * state_.time);
    total = plus(total, scaled(dir, a));
  }
  total = plus(total, distanceFixtureForce(proxy));
  total = clampedTo(total, params_.maxForceN);

  state_.goal = input.goal;
  state_.burr = Pose{grid_.gridToLps(proxy), input.goal.rotation};
  state_.force = grid_.gridVectorToLps(total);
  state_.torque = grid_.gridVectorToLps(shaft.torque);
  state_.cuttingForceN = length(contactForce);
  state_.inContact = move.blocked || shaft.spheresInContact > 0;
  state_.burrSpec = contact_.burr();
  state_.removedVolumeMm3 = removedVolumeMm3();
  maxForce_ = std::max(maxForce_, length(total));

  const int nearest = proximity_.query(proxy, contact_.burr().radiusMm(),
                                       params_.criticalMarginMm + params_.warningHysteresisMm, criticalDistance_);
  state_.nearestCriticalSegment = nearest;
  state_.nearestCriticalMm = nearest >= 0 ? criticalDistance_[nearest] : 1e9;
  updateCriticalDistances(proxy);
  updateWarnings();
  updateHeat(input, proxy, state_.drillOn && state_.speed > 0 && move.blocked);

  publisher_.publish(state_);
  lastGoalGrid_ = goal;
  ++tick_;
  return state_;
}

void DrillSimulation::updateWarnings() {
  for (std::size_t s = 0; s < warningActive_.size(); ++s) {
    const double d = criticalDistance_[s];
    if (!warningActive_[s] && d <= params_.criticalMarginMm) {
      warningActive_[s] = 1;
      ++warnings_;
      publishEvent(SimEventKind::WarningEnter, int(s), d);
    } else if (warningActive_[s] && d > params_.criticalMarginMm + params_.warningHysteresisMm) {
      warningActive_[s] = 0;
      publishEvent(SimEventKind::WarningLeave, int(s), std::isfinite(d) ? d : -1.0);
    }
  }
}

// Gives voxel v its occupancy `after` again; true when that changed it.
bool DrillSimulation::restoreVoxel(std::size_t v, uint8_t after) {
  const uint8_t before = grid_.occupancy()[v];
  if (before == after) return false;
  grid_.setOccupancy(v, after);
  if (publisher_.hasOccupancySubscribers()) publisher_.publish(OccupancyChange{uint32_t(v), after});
  const int seg = grid_.segmentCodes()[v] - 1;
  if (seg < 0) return true;
  removedUnits_[seg] -= int(after) - int(before);
  if (before < MaterialGrid::kSolidThreshold && after >= MaterialGrid::kSolidThreshold) {
    const Index3 ijk = grid_.indexOf(v);
    const SegmentMaterial& m = grid_.segments()[seg];
    publisher_.publish(VoxelRestoration{state_.time, ijk[0], ijk[1], ijk[2], m.labelValue, m.layer, removalCount_});
    --removed_[seg].voxels;
  }
  return true;
}

std::size_t DrillSimulation::undoLastStroke() {
  const bool wasOn = state_.drillOn;
  contact_.invalidate();
  std::size_t n = 0;
  strokes_.popStroke([&](std::size_t v, uint8_t before) { n += restoreVoxel(v, before); });
  if (wasOn) strokes_.beginStroke();  // the drill keeps running: what follows is a new stroke
  if (n) publishEvent(SimEventKind::StrokeUndone, -1, double(n));
  return n;
}

std::size_t DrillSimulation::reset() {
  strokes_.clear();
  if (state_.drillOn) strokes_.beginStroke();
  contact_.invalidate();
  const std::vector<uint8_t>& initial = grid_.initialOccupancy();
  std::size_t n = 0;
  for (std::size_t v = grid_.voxelCount(); v-- > 0;) n += restoreVoxel(v, initial[v]);  // highest voxel first, as before
  publishEvent(SimEventKind::Reset, -1, double(n));
  return n;
}

std::vector<SegmentRemovalTotal> DrillSimulation::removedBySegment() const {
  std::vector<SegmentRemovalTotal> out = removed_;
  for (std::size_t s = 0; s < out.size(); ++s) out[s].volumeMm3 = double(removedUnits_[s]) * grid_.voxelVolumeMm3() / 255.0;
  return out;
}

double DrillSimulation::removedVolumeMm3() const {
  int64_t units = 0;
  for (int64_t u : removedUnits_) units += u;
  return double(units) * grid_.voxelVolumeMm3() / 255.0;
}

std::shared_ptr<Volume> DrillSimulation::occupancyVolume() const {
  auto v = std::make_shared<Volume>(grid_.geometry(), ScalarType::UInt8);
  std::memcpy(v->bytes().data(), grid_.occupancy(), grid_.voxelCount());
  return v;
}

}  // namespace fivrs::sim
