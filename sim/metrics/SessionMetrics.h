#pragma once
// Skill metrics of one drilling session, the FIVRS / tb_skills_analysis set: procedure and
// drilling time, path length, mean velocity / acceleration / jerk, strokes (k-cosine) with their
// kinematics, force and removal, removal per segment, critical violations and burr time.
// Plain C++ on a format-neutral input (MetricsInput): the recording reader, a live session or a
// test fills it. `fivrs-cli metrics` prints toJson(); the Metrics dock plots and exports it.
//
// Definitions (the why is in SessionMetrics.cpp and MotionAnalysis.h):
// - procedure time: first to last drill pose.
// - drilling periods: the removal time stamps split wherever two consecutive ones are
//   `periodGapS` (0.2 s) or more apart; a period lasts from its first to its last removal, so an
//   isolated removal (or one tick's worth, all with one time stamp) counts 0 s and holds no
//   stroke. Drilling time is the sum of the periods.
// - path length: sum of |p_{i+1} - p_i| over ALL raw drill positions (no filtering).
// - derivatives: the positions are box-filtered into `filterStepS` (10 ms) bins, then
//   differentiated by forward differences on the bins' mean time stamps. Mean velocity,
//   acceleration and jerk are the time-weighted means of |v|, |a|, |j| on that series
//   (sum |dx| / elapsed time, as tb_skills_analysis computes them).
// - strokes: within each drilling period the filtered path is resampled every `strokeStepMm`
//   (0.5 mm) of arc length; k-cosine turning angles (k = 3) are computed on those points; the
//   pivots are the maxima of the runs above max(mean + max(std, minStdDeg), minPivotDeg), mean
//   and std pooled over the whole session. A period is cut into strokes at its pivots; period
//   boundaries always end a stroke.
// - force-to-axis angle: angle between the force and the drill axis of the nearest pose,
//   folded to 0..90 degrees (along the axis either way: 0, perpendicular: 90).
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/streams/Burr.h"
#include "GazeAnalysis.h"
#include "sim/streams/Pose.h"

namespace fivrs::sim {

// Everything the metrics read, independent of the file format. Times are session seconds,
// ascending within each list; parallel lists are used up to the shorter one's length.
struct MetricsInput {
  std::vector<double> poseTime;     // drill (device goal) poses
  std::vector<Vec3> drillPosition;  // LPS mm
  std::vector<Vec3> drillAxis;      // unit, tip towards handle
  std::vector<double> forceTime;
  std::vector<Vec3> force;          // N
  std::vector<double> removalTime;  // one entry per removed voxel
  std::vector<int> removalSegment;  // index into segmentNames; other values count as unlabelled
  std::vector<double> restorationTime;
  std::vector<int> restorationSegment;
  std::vector<std::pair<double, Burr>> burrChanges;  // (time, burr mounted from then on)
  std::vector<std::string> segmentNames;
  std::vector<bool> segmentCritical;
  double voxelVolumeMm3 = 1.0;
  std::size_t warnings = 0;  // critical-structure warnings entered
  // Eye tracking (empty without a tracker), session clock. gazeSegment says which segment
  // (index into segmentNames) a gaze point looks at; empty without a segmentation camera.
  std::vector<GazeSample> gaze;
  std::vector<PupilSample> pupil;
  GazeSegmentFunction gazeSegment;
  // Why segments may be missing or partial (GazeMetrics::notes), e.g. shared segment colours.
  std::vector<std::string> gazeNotes;
};

struct MetricsOptions {
  double periodGapS = 0.2;      // tb_skills_analysis drilling-sequence threshold
  double filterStepS = 0.010;   // box-filter bin for derivatives
  double strokeStepMm = 0.5;    // arc-length spacing of the k-cosine points
  int k = 3;                    // tb_skills_analysis k
  double minPivotDeg = 30.0;    // a pivot turns the path at least this much
  double minStdDeg = 5.0;       // floor of the std: a path of uniform curvature has no pivots
  double minCurvatureSpeedMmS = 0.5;  // slower samples are left out of curvature
  double contactForceN = 1e-3;  // weaker force samples are "no contact" (mean force, angle)
  GazeAnalysisOptions gaze;     // fixations, blinks (GazeAnalysis.h)
};

struct StrokeMetrics {
  double startS = 0, endS = 0;
  double pathLengthMm = 0;      // raw poses, ends interpolated
  double meanVelocityMmS = 0;   // path length / duration
  double meanAccelerationMmS2 = 0;
  double meanJerkMmS3 = 0;
  double meanCurvaturePerMm = 0;  // NaN when the drill never moved fast enough
  double meanForceN = 0;          // NaN without force samples in the stroke
  double meanForceAxisAngleDeg = 0;  // NaN without contact force in the stroke
  std::size_t voxelsRemoved = 0;     // removals in [start, end) ([start, end] for a period's last)
  double durationS() const { return endS - startS; }
};

struct SegmentRemoval {
  std::string name;
  bool critical = false;
  long long voxels = 0;   // removed minus restored
  double volumeMm3 = 0;
};

struct SessionMetrics {
  double procedureTimeS = 0;
  double drillingTimeS = 0;
  std::vector<std::pair<double, double>> drillingPeriods;
  double pathLengthMm = 0;
  double meanVelocityMmS = 0;
  double meanAccelerationMmS2 = 0;
  double meanJerkMmS3 = 0;
  std::vector<StrokeMetrics> strokes;
  double meanForceN = 0;  // mean |F| over the samples in contact (|F| >= contactForceN)
  double maxForceN = 0;
  std::vector<SegmentRemoval> removed;  // one per segment, then "(unlabelled)" when any
  double removedVolumeMm3 = 0;
  long long criticalViolations = 0;  // voxels removed from critical segments (undo keeps them)
  std::size_t warnings = 0;
  std::vector<std::pair<std::string, double>> burrTimeFractions;  // "4 mm cutting" -> 0..1
  std::optional<GazeMetrics> gaze;  // when the input has gaze or pupil samples

  std::size_t strokeCount() const { return strokes.size(); }
  // The INTERFACES.md `fivrs-cli metrics --json` object (nlohmann ordered, `indent` as dump()).
  std::string toJson(int indent = 2) const;
  // Two CSV sections separated by one empty line: "metric,value" rows (summaryCsv), then one
  // row per stroke with a header (strokesCsv). NaN is written as an empty field.
  std::string toCsv() const;
  std::string summaryCsv() const;
  // The rows of summaryCsv() as (metric, value): every number of toJson() flattened, arrays as
  // their counts, removal per segment (zeros included) and burr fractions a row each, NaN as "".
  // The study table (fivrs-cli study) makes one column of each.
  std::vector<std::pair<std::string, std::string>> summaryRows() const;
  std::string strokesCsv() const;
};

SessionMetrics computeSessionMetrics(const MetricsInput& input, const MetricsOptions& options = {});

// Several sessions side by side (the Metrics dock's export): the summary with one column per
// session ("metric,<label>,<label>..."; a metric a session lacks is empty), an empty line, then
// every session's strokes with the session's label in the first column.
struct LabelledMetrics {
  std::string label;
  const SessionMetrics* metrics = nullptr;
};
std::string comparisonCsv(const std::vector<LabelledMetrics>& sessions);
// {"sessions": [{"label": ..., "metrics": {toJson()}}, ...]}
std::string comparisonJson(const std::vector<LabelledMetrics>& sessions, int indent = 2);

}  // namespace fivrs::sim
