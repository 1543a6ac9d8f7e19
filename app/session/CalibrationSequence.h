#pragma once
// The eye tracker's 9-target calibration / validation sequence, as FIVRS ran it in the headset:
// a 5 s countdown, then targets at the centre, the four corners and the four edge midpoints of
// 80 % of the view, 2 s each. Gaze recorded while a target shows (after a settling time, and
// only confident samples) gives the validation accuracy: the mean angle between where the
// trainee looked and the target, in degrees. Timing, target positions and accuracy live here,
// without widgets or VTK; the session draws the targets (CalibrationDisplay).
#include <vector>

#include "sim/streams/GazeSample.h"

namespace fivrs::session {

struct CalibrationOptions {
  double countdownS = 5.0;
  double targetS = 2.0;
  double extent = 0.8;         // targets span this fraction of the view
  double depthFraction = 0.8;  // drawn at this fraction of the camera-to-anatomy distance
  double settleS = 0.5;        // the eyes' saccade to a new target: not counted
  double minConfidence = 0.6;
};

class CalibrationSequence {
 public:
  enum class Phase { Idle, Countdown, Target, Done };
  struct Target { double x, y; };  // normalised view coordinates, 0..1, origin bottom left

  explicit CalibrationSequence(CalibrationOptions options = {});
  const CalibrationOptions& options() const { return options_; }
  static std::vector<Target> targets(double extent);

  // Starts (or restarts) at session time `now`; the view's vertical field of view and aspect
  // turn normalised positions into angles.
  void start(double now, double verticalFovDeg, double aspect);
  // Moves the sequence to `now`. Returns true when the phase or target changed.
  bool advance(double now);
  Phase phase() const { return phase_; }
  int targetIndex() const { return target_; }  // valid in Phase::Target
  const Target& target() const { return targets_[std::size_t(target_)]; }
  int targetCount() const { return int(targets_.size()); }
  double secondsLeft(double now) const;  // of the countdown or the current target

  // A gaze sample (session clock): counted for the target it was shown during.
  void addGaze(const sim::GazeSample& gaze);

  struct Result {
    int targetsMeasured = 0;            // targets with enough confident gaze
    double meanErrorDeg = 0, maxErrorDeg = 0;
    std::vector<double> perTargetDeg;   // NaN for targets without gaze
  };
  Result result() const;
  // The angle between the view rays through two normalised positions.
  double angleDeg(double x0, double y0, double x1, double y1) const;

 private:
  CalibrationOptions options_;
  std::vector<Target> targets_;
  Phase phase_ = Phase::Idle;
  int target_ = -1;
  double start_ = 0, tanHalfV_ = 0.5, aspect_ = 1;
  std::vector<double> errorSum_;
  std::vector<int> errorCount_;
};

}  // namespace fivrs::session
