#pragma once
// The eye tracker's 9-target calibration / validation sequence, as FIVRS ran it in the headset:
// a 5 s countdown, then targets at the centre, the four corners and the four edge midpoints of
// 80 % of the view, 2 s each. Gaze recorded while a target shows (after a settling time, and
// only confident samples) gives the validation accuracy: the mean angle between where the
// trainee looked and the target, in degrees. For a tracker that calibrates itself (Pupil's HMD
// calibration) the same sequence is the calibration pass: the settled part of each target's
// time is its reference window, and confident pupil samples in it say whether the eyes were
// seen there at all. Timing, target positions and accuracy live here,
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
  // countdownS < 0: the options' countdown (a validation right after a calibration is shorter).
  void start(double now, double verticalFovDeg, double aspect, double countdownS = -1);
  // Back to Idle (a calibration the tracker refused); the result so far is kept.
  void cancel();
  // Moves the sequence to `now`. Returns true when the phase or target changed.
  bool advance(double now);
  Phase phase() const { return phase_; }
  int targetIndex() const { return target_; }  // valid in Phase::Target
  const Target& target() const { return targets_[std::size_t(target_)]; }
  int targetCount() const { return int(targets_.size()); }
  double secondsLeft(double now) const;  // of the countdown or the current target

  // A gaze sample (session clock): counted for the target it was shown during.
  void addGaze(const sim::GazeSample& gaze);
  // A pupil sample (session clock): confident ones are counted for the target shown then.
  void addPupil(const sim::PupilSample& pupil);
  // The settled part of target i's time on the session clock, [*from, *to): the eyes rest on it.
  void referenceWindow(int target, double* from, double* to) const;
  int confidentPupilSamples(int target) const;
  // Targets with at least `minSamples` confident pupil samples.
  int targetsWithConfidentPupils(int minSamples) const;

  struct Result {
    int targetsMeasured = 0;            // targets with enough confident gaze
    double meanErrorDeg = 0, maxErrorDeg = 0;
    std::vector<double> perTargetDeg;   // NaN for targets without gaze
  };
  Result result() const;
  // The angle between the view rays through two normalised positions.
  double angleDeg(double x0, double y0, double x1, double y1) const;
  double tanHalfVertical() const { return tanHalfV_; }
  double aspect() const { return aspect_; }

 private:
  CalibrationOptions options_;
  std::vector<Target> targets_;
  Phase phase_ = Phase::Idle;
  int target_ = -1;
  // The target shown at session time t (after the settling time), or -1.
  int settledTargetAt(double t) const;

  double start_ = 0, countdownS_ = 5, tanHalfV_ = 0.5, aspect_ = 1;
  std::vector<double> errorSum_;
  std::vector<int> errorCount_, pupilCount_;
};

}  // namespace fivrs::session
