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

void CalibrationSequence::start(double now, double verticalFovDeg, double aspect) {
  start_ = now;
  tanHalfV_ = std::tan(0.5 * std::clamp(verticalFovDeg, 1.0, 170.0) * kPi / 180.0);
  aspect_ = aspect > 0 ? aspect : 1.0;
  phase_ = Phase::Countdown;
  target_ = -1;
  errorSum_.assign(targets_.size(), 0.0);
  errorCount_.assign(targets_.size(), 0);
}

bool CalibrationSequence::advance(double now) {
  if (phase_ == Phase::Idle || phase_ == Phase::Done) return false;
  const Phase before = phase_;
  const int beforeTarget = target_;
  const double t = now - start_;
  if (t < options_.countdownS) {
    phase_ = Phase::Countdown;
  } else {
    const int i = int((t - options_.countdownS) / options_.targetS);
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
  if (phase_ == Phase::Countdown) return std::max(0.0, options_.countdownS - t);
  if (phase_ == Phase::Target) return std::max(0.0, options_.countdownS + (target_ + 1) * options_.targetS - t);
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

void CalibrationSequence::addGaze(const sim::GazeSample& g) {
  if (phase_ == Phase::Idle || errorSum_.empty() || g.confidence < options_.minConfidence) return;
  const double t = g.time - start_ - options_.countdownS;
  if (t < 0) return;
  const int i = int(t / options_.targetS);
  if (i >= int(targets_.size()) || t - i * options_.targetS < options_.settleS) return;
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
