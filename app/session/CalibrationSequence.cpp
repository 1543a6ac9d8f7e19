#include "CalibrationSequence.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fivrs::session {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

CalibrationSequence::CalibrationSequence(CalibrationOptions options)
    : options_(options), targets_(targets(options.extent)) {}

std::vector<CalibrationSequence::Target> CalibrationSequence::targets(double extent) {
  const double lo = 0.5 - 0.5 * extent, hi = 0.5 + 0.5 * extent;
  // Centre first (the easiest to find), then the corners, then the edge midpoints.
  return {{0.5, 0.5}, {lo, hi}, {hi, hi}, {hi, lo}, {lo, lo}, {0.5, hi}, {hi, 0.5}, {0.5, lo}, {lo, 0.5}};
}

void CalibrationSequence::start(double now, double verticalFovDeg, double aspect, double countdownS) {
  start_ = now;
  countdownS_ = countdownS >= 0 ? countdownS : options_.countdownS;
  tanHalfV_ = std::tan(0.5 * std::clamp(verticalFovDeg, 1.0, 170.0) * kPi / 180.0);
  aspect_ = aspect > 0 ? aspect : 1.0;
  phase_ = Phase::Countdown;
  target_ = -1;
  errorSum_.assign(targets_.size(), 0.0);
  errorCount_.assign(targets_.size(), 0);
  pupilCount_.assign(targets_.size(), 0);
}

void CalibrationSequence::cancel() {
  phase_ = Phase::Idle;
  target_ = -1;
}

bool CalibrationSequence::advance(double now) {
  if (phase_ == Phase::Idle || phase_ == Phase::Done) return false;
  const Phase before = phase_;
  const int beforeTarget = target_;
  const double t = now - start_;
  if (t < countdownS_) {
    phase_ = Phase::Countdown;
  } else {
    const int i = int((t - countdownS_) / options_.targetS);
    if (i >= int(targets_.size())) {
      phase_ = Phase::Done;
      target_ = -1;
    } else {
      phase_ = Phase::Target;
      target_ = i;
    }
  }
  return phase_ != before || target_ != beforeTarget;
}

double CalibrationSequence::secondsLeft(double now) const {
  const double t = now - start_;
  if (phase_ == Phase::Countdown) return std::max(0.0, countdownS_ - t);
  if (phase_ == Phase::Target) return std::max(0.0, countdownS_ + (target_ + 1) * options_.targetS - t);
  return 0.0;
}

double CalibrationSequence::angleDeg(double x0, double y0, double x1, double y1) const {
  const double tanHalfH = tanHalfV_ * aspect_;
  const double a[3] = {(2 * x0 - 1) * tanHalfH, (2 * y0 - 1) * tanHalfV_, 1.0};
  const double b[3] = {(2 * x1 - 1) * tanHalfH, (2 * y1 - 1) * tanHalfV_, 1.0};
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  return std::acos(std::clamp(dot / (na * nb), -1.0, 1.0)) * 180.0 / kPi;
}

int CalibrationSequence::settledTargetAt(double time) const {
  const double t = time - start_ - countdownS_;
  if (t < 0) return -1;
  const int i = int(t / options_.targetS);
  if (i >= int(targets_.size()) || t - i * options_.targetS < options_.settleS) return -1;
  return i;
}

void CalibrationSequence::referenceWindow(int target, double* from, double* to) const {
  const double begin = start_ + countdownS_ + target * options_.targetS;
  *from = begin + options_.settleS;
  *to = begin + options_.targetS;
}

void CalibrationSequence::addPupil(const sim::PupilSample& p) {
  if (phase_ == Phase::Idle || pupilCount_.empty() || p.confidence < options_.minConfidence) return;
  const int i = settledTargetAt(p.time);
  if (i >= 0) ++pupilCount_[std::size_t(i)];
}

int CalibrationSequence::confidentPupilSamples(int target) const {
  return target >= 0 && target < int(pupilCount_.size()) ? pupilCount_[std::size_t(target)] : 0;
}

int CalibrationSequence::targetsWithConfidentPupils(int minSamples) const {
  int n = 0;
  for (int c : pupilCount_) n += c >= minSamples;
  return n;
}

void CalibrationSequence::addGaze(const sim::GazeSample& g) {
  if (phase_ == Phase::Idle || errorSum_.empty() || g.confidence < options_.minConfidence) return;
  const int i = settledTargetAt(g.time);
  if (i < 0) return;
  const Target& target = targets_[std::size_t(i)];
  errorSum_[std::size_t(i)] += angleDeg(g.normX, g.normY, target.x, target.y);
  ++errorCount_[std::size_t(i)];
}

CalibrationSequence::Result CalibrationSequence::result() const {
  Result r;
  double sum = 0;
  for (std::size_t i = 0; i < errorSum_.size(); ++i) {
    // A handful of samples is a blink-interrupted glance, not a measurement.
    if (errorCount_[i] < 5) {
      r.perTargetDeg.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    const double e = errorSum_[i] / errorCount_[i];
    r.perTargetDeg.push_back(e);
    sum += e;
    r.maxErrorDeg = std::max(r.maxErrorDeg, e);
    ++r.targetsMeasured;
  }
  r.meanErrorDeg = r.targetsMeasured ? sum / r.targetsMeasured : std::numeric_limits<double>::quiet_NaN();
  return r;
}

}  // namespace fivrs::session
