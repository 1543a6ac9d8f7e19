#include "SessionMetrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "MetricsVec.h"
#include "MotionAnalysis.h"

namespace fivrs::sim {

using namespace mvec;
using motion::Track;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// tb_skills_analysis _find_drilling_seq: split where consecutive removals are >= gap apart.
// Periods of zero length (one isolated removal, or one tick whose removals share a time stamp)
// are dropped: they last 0 s and no pose lies inside them to make a stroke of.
// `times` is sorted.
std::vector<std::pair<double, double>> findDrillingPeriods(const std::vector<double>& times, double gap) {
  std::vector<std::pair<double, double>> periods;
  std::size_t start = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const bool last = i + 1 == times.size();
    if (!last && times[i + 1] - times[i] < gap) continue;
    if (times[i] > times[start]) periods.emplace_back(times[start], times[i]);
    start = i + 1;
  }
  return periods;
}

// The samples of `x` with t in [t0, t1].
Track slice(const Track& x, double t0, double t1) {
  const auto lo = std::lower_bound(x.t.begin(), x.t.end(), t0);
  const auto hi = std::upper_bound(lo, x.t.end(), t1);
  Track out;
  out.t.assign(lo, hi);
  out.v.assign(x.v.begin() + (lo - x.t.begin()), x.v.begin() + (hi - x.t.begin()));
  return out;
}

// Everything computed once per session and shared by the strokes.
struct Prepared {
  Prepared(const MetricsInput& input, const MetricsOptions& options) : in(input), opt(options) {}
  const MetricsInput& in;
  const MetricsOptions& opt;
  std::size_t poses = 0, forces = 0;
  Track filtered, velocity, acceleration;
  std::vector<double> removalTimes;  // sorted

  // [t0, t1), or [t0, t1] when `closed`: the last stroke of a period keeps the period's end.
  std::pair<std::size_t, std::size_t> range(const std::vector<double>& t, std::size_t n, double t0,
                                            double t1, bool closed) const {
    const auto end = t.begin() + long(n);
    const auto lo = std::lower_bound(t.begin(), end, t0);
    const auto hi = closed ? std::upper_bound(lo, end, t1) : std::lower_bound(lo, end, t1);
    return {std::size_t(lo - t.begin()), std::size_t(hi - t.begin())};
  }

  std::size_t nearestPose(double at) const {
    const auto end = in.poseTime.begin() + long(poses);
    const std::size_t i = std::size_t(std::lower_bound(in.poseTime.begin(), end, at) - in.poseTime.begin());
    if (i == 0) return 0;
    if (i == poses) return poses - 1;
    return at - in.poseTime[i - 1] <= in.poseTime[i] - at ? i - 1 : i;
  }
};

// Folded to 0..90: pushing along the axis towards the handle or away from it is the same
// contact orientation. (tb_skills_analysis reports 90 minus this, the angle to the bone plane.)
double forceAxisAngleDeg(const Vec3& f, const Vec3& axis) {
  const double nf = norm(f), na = norm(axis);
  if (nf <= 0 || na <= 0) return kNaN;
  const double c = std::min(1.0, std::abs(dot(f, axis)) / (nf * na));
  return std::acos(c) * 180.0 / kPi;
}

StrokeMetrics strokeMetrics(const Prepared& p, double t0, double t1, bool lastOfPeriod) {
  StrokeMetrics s;
  s.startS = t0;
  s.endS = t1;
  s.pathLengthMm = motion::pathLength(p.in.poseTime, p.in.drillPosition, t0, t1);
  s.meanVelocityMmS = t1 > t0 ? s.pathLengthMm / (t1 - t0) : 0.0;
  s.meanAccelerationMmS2 = motion::meanRate(p.velocity, t0, t1);
  s.meanJerkMmS3 = motion::meanRate(p.acceleration, t0, t1);
  s.meanCurvaturePerMm = motion::meanCurvature(p.filtered, t0, t1, p.opt.minCurvatureSpeedMmS);

  const auto [flo, fhi] = p.range(p.in.forceTime, p.forces, t0, t1, lastOfPeriod);
  double forceSum = 0, angleSum = 0;
  std::size_t contacts = 0, angles = 0;
  for (std::size_t i = flo; i < fhi; ++i) {
    const double f = norm(p.in.force[i]);
    if (f < p.opt.contactForceN) continue;
    forceSum += f;
    ++contacts;
    if (p.poses == 0 || p.in.drillAxis.size() < p.poses) continue;
    const double a = forceAxisAngleDeg(p.in.force[i], p.in.drillAxis[p.nearestPose(p.in.forceTime[i])]);
    if (std::isnan(a)) continue;
    angleSum += a;
    ++angles;
  }
  s.meanForceN = contacts ? forceSum / double(contacts) : kNaN;
  s.meanForceAxisAngleDeg = angles ? angleSum / double(angles) : kNaN;

  const auto [rlo, rhi] = p.range(p.removalTimes, p.removalTimes.size(), t0, t1, lastOfPeriod);
  s.voxelsRemoved = rhi - rlo;
  return s;
}

// The k-cosine points of one drilling period and their turning angles.
struct PeriodShape {
  Track points;
  std::vector<double> k;
};

void computeStrokes(const Prepared& p, SessionMetrics& m) {
  std::vector<PeriodShape> shapes;
  std::vector<double> pooled;
  for (const auto& [t0, t1] : m.drillingPeriods) {
    PeriodShape shape;
    shape.points = motion::resampleByArcLength(slice(p.filtered, t0, t1), p.opt.strokeStepMm);
    shape.k = motion::kCosineDeg(shape.points.v, p.opt.k);
    for (double k : shape.k)
      if (!std::isnan(k)) pooled.push_back(k);
    shapes.push_back(std::move(shape));
  }
  // Mean and (population) std over the whole session, as tb_skills_analysis pools every
  // drilling pose. The floors keep straight lines and circles, whose angles differ only by
  // rounding, from being cut at random.
  double mean = 0, var = 0;
  for (double k : pooled) mean += k;
  if (!pooled.empty()) mean /= double(pooled.size());
  for (double k : pooled) var += (k - mean) * (k - mean);
  if (!pooled.empty()) var /= double(pooled.size());
  const double threshold = std::max(mean + std::max(std::sqrt(var), p.opt.minStdDeg), p.opt.minPivotDeg);

  for (std::size_t i = 0; i < m.drillingPeriods.size(); ++i) {
    const auto [t0, t1] = m.drillingPeriods[i];
    std::vector<double> cuts{t0};
    for (std::size_t pivot : motion::pivotIndices(shapes[i].k, threshold)) {
      const double at = shapes[i].points.t[pivot];
      if (at > cuts.back() && at < t1) cuts.push_back(at);
    }
    cuts.push_back(t1);
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c)
      m.strokes.push_back(strokeMetrics(p, cuts[c], cuts[c + 1], c + 2 == cuts.size()));
  }
}

void computeRemoval(const MetricsInput& in, SessionMetrics& m) {
  const std::size_t segments = in.segmentNames.size();
  std::vector<long long> net(segments + 1, 0);  // the last slot: unlabelled
  auto slot = [&](int s) { return s >= 0 && std::size_t(s) < segments ? std::size_t(s) : segments; };
  auto critical = [&](std::size_t s) { return s < segments && s < in.segmentCritical.size() && in.segmentCritical[s]; };
  bool anyUnlabelled = false;
  for (int s : in.removalSegment) {
    const std::size_t i = slot(s);
    ++net[i];
    anyUnlabelled |= i == segments;
    // A violation stays one when the stroke is undone: the trainee did cut the structure.
    if (critical(i)) ++m.criticalViolations;
  }
  for (int s : in.restorationSegment) {
    const std::size_t i = slot(s);
    --net[i];
    anyUnlabelled |= i == segments;
  }
  for (std::size_t i = 0; i <= segments; ++i) {
    if (i == segments && !anyUnlabelled) break;
    SegmentRemoval r;
    r.name = i < segments ? in.segmentNames[i] : "(unlabelled)";
    r.critical = critical(i);
    r.voxels = net[i];
    r.volumeMm3 = double(net[i]) * in.voxelVolumeMm3;
    m.removedVolumeMm3 += r.volumeMm3;
    m.removed.push_back(std::move(r));
  }
}

// Each burr is mounted from its change to the next; the first one is taken to have been
// mounted since the procedure started (a recording writes the burr at every file start).
void computeBurrTime(const MetricsInput& in, double t0, double t1, SessionMetrics& m) {
  if (in.burrChanges.empty()) return;
  auto changes = in.burrChanges;
  std::stable_sort(changes.begin(), changes.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  auto add = [&](const std::string& label, double seconds) {
    for (auto& [l, f] : m.burrTimeFractions)
      if (l == label) {
        f += seconds;
        return;
      }
    m.burrTimeFractions.emplace_back(label, seconds);
  };
  const double total = t1 - t0;
  if (!(total > 0)) {
    add(burrLabel(changes.front().second), 1.0);
    return;
  }
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const double from = i == 0 ? t0 : std::max(changes[i].first, t0);
    const double to = i + 1 < changes.size() ? std::min(changes[i + 1].first, t1) : t1;
    if (to > from || i == 0) add(burrLabel(changes[i].second), std::max(0.0, to - from));
  }
  for (auto& entry : m.burrTimeFractions) entry.second /= total;
}

}  // namespace

SessionMetrics computeSessionMetrics(const MetricsInput& in, const MetricsOptions& opt) {
  SessionMetrics m;
  Prepared p{in, opt};
  p.poses = std::min(in.poseTime.size(), in.drillPosition.size());
  p.forces = std::min(in.forceTime.size(), in.force.size());
  m.warnings = in.warnings;

  const double t0 = p.poses ? in.poseTime.front() : 0.0;
  const double t1 = p.poses ? in.poseTime[p.poses - 1] : 0.0;
  m.procedureTimeS = t1 - t0;
  for (std::size_t i = 1; i < p.poses; ++i)
    m.pathLengthMm += norm(sub(in.drillPosition[i], in.drillPosition[i - 1]));

  p.filtered = motion::boxFilter(in.poseTime, in.drillPosition, opt.filterStepS);
  p.velocity = motion::differentiate(p.filtered);
  p.acceleration = motion::differentiate(p.velocity);
  m.meanVelocityMmS = motion::meanRate(p.filtered, -kInf, kInf);
  m.meanAccelerationMmS2 = motion::meanRate(p.velocity, -kInf, kInf);
  m.meanJerkMmS3 = motion::meanRate(p.acceleration, -kInf, kInf);

  double forceSum = 0;
  std::size_t contacts = 0;
  for (std::size_t i = 0; i < p.forces; ++i) {
    const double f = norm(in.force[i]);
    m.maxForceN = std::max(m.maxForceN, f);
    if (f < opt.contactForceN) continue;
    forceSum += f;
    ++contacts;
  }
  m.meanForceN = contacts ? forceSum / double(contacts) : 0.0;

  p.removalTimes = in.removalTime;
  std::sort(p.removalTimes.begin(), p.removalTimes.end());
  m.drillingPeriods = findDrillingPeriods(p.removalTimes, opt.periodGapS);
  for (const auto& [a, b] : m.drillingPeriods) m.drillingTimeS += b - a;
  computeStrokes(p, m);
  computeRemoval(in, m);
  computeBurrTime(in, t0, t1, m);
  if (!in.gaze.empty() || !in.pupil.empty()) {
    m.gaze = analyseGaze(in.gaze, in.pupil, in.gazeSegment, in.segmentNames, opt.gaze);
    m.gaze->notes = in.gazeNotes;
  }
  return m;
}

}  // namespace fivrs::sim
