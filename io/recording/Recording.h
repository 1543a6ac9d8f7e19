#pragma once
// A whole recorded session in memory, concatenated across its batch files: what replay and
// metrics work from. Filled by readRecording() (SessionReader.h).
#include <string>
#include <vector>

#include "RecordingMetadata.h"
#include "sim/streams/GazeSample.h"
#include "sim/streams/SimulationOutput.h"

namespace fivrs::recording {

struct PoseSample {
  double time = 0.0;
  sim::Pose pose;
};

struct WrenchSample {
  double time = 0.0;
  Vec3 force{0, 0, 0};   // N
  Vec3 torque{0, 0, 0};  // N*m
};

struct RecordedEvent {
  double time = 0.0;
  std::string kind;   // simEventKindName(): "drill_on", "warning_enter"...
  std::string value;  // segment name, burr label, voxel count, or ""
  double number = 0.0;  // SimEvent::value (warning distance mm, voxels restored)
};

struct BurrSample {
  double time = 0.0;
  sim::Burr burr;
};

// One tick as recorded: both poses and the wrench share its time stamp.
struct RecordedState {
  double time = 0.0;
  sim::Pose goal;  // drill_pose
  sim::Pose burr;  // burr_pose
  Vec3 force{0, 0, 0};
  Vec3 torque{0, 0, 0};
};

// /physics_data/continuous_data/critical_distance: the burr surface's distance to each critical
// structure at the pose rate (+inf where not yet known). Empty in recordings made before it.
struct CriticalDistanceSeries {
  std::vector<std::string> segments;  // structure names, in column order
  std::vector<double> time;
  std::vector<float> distanceMm;      // time.size() x segments.size(), row by row
  float at(std::size_t row, std::size_t structure) const { return distanceMm[row * segments.size() + structure]; }
};

// /physics_data/continuous_data/temperature: the heat estimate at the pose rate. Empty in
// recordings made before it.
struct TemperatureSeries {
  std::vector<std::string> segments;  // structure names, in column order (as critical_distance)
  std::vector<double> time;
  std::vector<float> burrC;
  std::vector<float> structureC;      // time.size() x segments.size(), row by row
  std::vector<uint8_t> irrigation;    // 1 while irrigating
  float at(std::size_t row, std::size_t structure) const { return structureC[row * segments.size() + structure]; }
};

struct Recording {
  RecordingMetadata meta;  // the first file's; meta.segments resolves segment indices
  // layer and segmentIndex are filled from voxel_layer and the segment table.
  std::vector<sim::VoxelRemoval> removals;
  std::vector<sim::VoxelRestoration> restorations;
  std::vector<PoseSample> drillPoses, burrPoses;
  std::vector<PoseSample> cameraPoses;  // the session's view camera (empty for headless runs)
  std::vector<WrenchSample> wrenches;
  std::vector<RecordedEvent> events;
  // Every file starts with the burr then mounted, so two equal rows in a row (at a file start)
  // are not a change.
  std::vector<BurrSample> burrChanges;
  CriticalDistanceSeries criticalDistance;
  TemperatureSeries temperature;
  // /gaze_data (empty without an eye tracker), sorted by time; pupil holds every eye.
  std::vector<sim::GazeSample> gaze;
  std::vector<sim::PupilSample> pupil;
  std::vector<std::string> files;     // in file_index order
  // What a user should know but that does not stop reading: a file that was being written when
  // the recorder was killed, removals lost to a disk error (event_index gaps)...
  std::vector<std::string> warnings;

  // drillPoses, burrPoses and wrenches zipped by row (they are written together, one row each
  // per tick); the shortest of the three decides the length.
  std::vector<RecordedState> states() const;
  // The newest time stamp of any group, 0 when empty.
  double endTime() const;
};

}  // namespace fivrs::recording
