#pragma once
// What the drilling simulation publishes, tick by tick, to its consumers (render thread,
// recorder, audio, metrics). Plain structs, copied through lock-free rings (SpscRing.h).
#include <cstddef>
#include <cstdint>

#include "Burr.h"
#include "Pose.h"

namespace fivrs::sim {

// A voxel's material changed (fractional removal, or restored by undo/reset). The render thread
// applies these to the displayed occupancy and uploads the dirty box.
struct OccupancyChange {
  uint32_t voxel = 0;     // linear index on the anatomy grid (i fastest)
  uint8_t occupancy = 0;  // new value: 255 untouched, 0 removed
};

// A voxel crossed from material to removed (occupancy below half): the recording's
// voxels_removed row. eventIndex counts removals of the whole session, from 0, never restarting.
struct VoxelRemoval {
  double time = 0.0;  // simulation seconds since the session start
  int32_t i = 0, j = 0, k = 0;
  int32_t label = 0;         // segment label value the voxel had
  int32_t layer = 0;         // label layer of that segment
  int32_t segmentIndex = -1; // index into the segment table, -1 when unlabelled material
  uint64_t eventIndex = 0;
};

// A removed voxel given back by "undo stroke" or "reset". Applied after the first
// `removalsBefore` removals and before the next, which is what makes replay exact.
struct VoxelRestoration {
  double time = 0.0;
  int32_t i = 0, j = 0, k = 0;
  int32_t label = 0;
  int32_t layer = 0;
  uint64_t removalsBefore = 0;
};

// The state after one tick. Published every tick (poses at the haptic rate).
struct DrillState {
  uint64_t tick = 0;
  double time = 0.0;
  Pose goal;                  // device pose (recording: drill_pose)
  Pose burr;                  // proxy pose, never inside material (recording: burr_pose)
  Vec3 force{0, 0, 0};        // N, rendered to the device (LPS)
  Vec3 torque{0, 0, 0};       // N*m about the burr centre
  double cuttingForceN = 0.0; // |contact force| without vibration (drives the sound's pitch)
  bool drillOn = false;
  double speed = 0.0;
  bool inContact = false;
  Burr burrSpec;
  double removedVolumeMm3 = 0.0;     // session total, fractional
  double nearestCriticalMm = 1e9;    // burr surface to the nearest critical voxel centre
  int32_t nearestCriticalSegment = -1;
  // The burr surface's distance (mm) to each critical segment, in segment-table order of the
  // critical ones (the first kMaxCriticalDistances): the recording's critical_distance row.
  // +inf until the distance field is ready (built in the background when the session starts).
  static constexpr std::size_t kMaxCriticalDistances = 16;
  float criticalDistanceMm[kMaxCriticalDistances] = {};
  uint8_t criticalDistanceCount = 0;  // entries of criticalDistanceMm in use
  // Heat (ThermalModel.h): °C at the burr and at each critical segment's hottest cell, in the
  // order of criticalDistanceMm (the first criticalDistanceCount); irrigation as the input says.
  float burrTemperatureC = 37.f;
  float criticalTemperatureC[kMaxCriticalDistances] = {};
  bool irrigation = false;
};

enum class SimEventKind : uint8_t {
  DrillOn,
  DrillOff,
  BurrChange,          // burr holds the new burr
  WarningEnter,        // segmentIndex came within the critical margin; value = distance mm
  WarningLeave,        // segmentIndex is beyond the margin again
  CriticalViolation,   // material of a critical segment was removed (segmentIndex)
  StrokeUndone,        // value = voxels restored
  Reset,               // value = voxels restored
  DeviceDisconnected,  // the drill was stopped because its command device went away
  DeviceConnected,
  ClutchOn,
  ClutchOff,
  // Noted by the session (SimulationCommand::Note), so they land on the simulation clock in the
  // recording with everything else.
  EyeCalibrationStart,
  EyeCalibrationResult,  // value = validation accuracy, mean angular error in degrees
  EyeTrackerConnected,
  EyeTrackerLost,
  EyeCalibrationSent,    // the targets went to the tracker's own calibration; value = reference points
  EyeCalibrationFailed,  // value = why: 1 refused, 2 no answer / lost, 3 too few confident pupil
                         // samples, 4 the tracker's fit failed, 5 not connected
  IrrigationOn,
  IrrigationOff,
  HeatWarningEnter,      // segmentIndex stayed above the heat threshold (ThermalModel.h); value = °C
  HeatWarningLeave,      // segmentIndex cooled below it again; value = °C
};

// The recording's events/kind spelling: "drill_on", "warning_enter"...
const char* simEventKindName(SimEventKind kind);

struct SimEvent {
  double time = 0.0;
  SimEventKind kind = SimEventKind::DrillOn;
  int32_t segmentIndex = -1;
  double value = 0.0;
  Burr burr;
};

}  // namespace fivrs::sim
