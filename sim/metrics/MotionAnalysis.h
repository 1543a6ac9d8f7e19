#pragma once
// The signal processing behind the skill metrics (SessionMetrics.h): de-noising the 1 kHz drill
// path, finite-difference derivatives, arc-length resampling and k-cosine stroke pivots.
// Plain C++, no Qt. Every function takes time-sorted samples.
#include <cstddef>
#include <vector>

#include "core/ImageGeometry.h"

namespace fivrs::sim::motion {

// A sampled vector signal (positions, velocities...), t in seconds, ascending.
struct Track {
  std::vector<double> t;
  std::vector<Vec3> v;
  std::size_t size() const { return t.size(); }
};

// Box-filter decimation: the samples are grouped into bins of `step` seconds anchored at the
// first time stamp and each bin becomes one sample, the mean of its times and of its values.
// Why: differentiating 1 kHz positions amplifies sensor noise by 1/dt per order (jerk by 1e9);
// the bin mean is a low-pass that keeps lines exact, shifts a parabola by a constant (so its
// derivatives stay exact) and shrinks a circle of radius R by a relative (w*step)^2/24.
// A trailing bin that spans less than half a step is dropped (it would carry a different
// offset than the others and fake a jerk at the end).
Track boxFilter(const std::vector<double>& t, const std::vector<Vec3>& v, double step);

// Forward differences, each placed at the midpoint of its two samples:
// d_i = (v_{i+1} - v_i) / (t_{i+1} - t_i) at (t_i + t_{i+1}) / 2. Pairs with dt <= 0 are skipped.
Track differentiate(const Track& x);

// The time-weighted mean of |dx/dt| over the samples of x with t in [t0, t1]:
// sum |x_{i+1} - x_i| / (t_last - t_first). Applied to positions it is the mean speed, to
// velocities the mean |acceleration|, to accelerations the mean |jerk| (the tb_skills_analysis
// definitions). 0 with fewer than two samples.
double meanRate(const Track& x, double t0, double t1);

// The mean of |v x a| / |v|^3 (1/mm) over the interior samples of the position track `p` with
// t in [t0, t1], v and a from central differences at each sample. Samples slower than
// `minSpeed` (mm/s) are skipped: a resting drill makes curvature 0/0. NaN when none is left.
double meanCurvature(const Track& p, double t0, double t1, double minSpeed);

// The length of the polyline (t, p) between times t0 and t1, the end points interpolated, so
// lengths of adjacent windows add up to the length of their union exactly.
double pathLength(const std::vector<double>& t, const std::vector<Vec3>& p, double t0, double t1);

// One point every `stepMm` of arc length along the polyline, starting at its first point, each
// with its interpolated time; the last point is appended when it lies at least half a step
// beyond the previous one. Why: at 1 kHz a point k samples away is microns away and the
// k-cosine would measure noise; per millimetre of path it measures the shape of the motion.
Track resampleByArcLength(const Track& p, double stepMm);

// The k-cosine turning angle at every point in degrees (tb_skills_analysis): with
// a = q_i - q_{i-k} and b = q_i - q_{i+k}, K_i = 180 - angle(a, b); 0 on a straight path,
// 180 at a full reversal. NaN for the first and last k points and where a or b is zero.
std::vector<double> kCosineDeg(const std::vector<Vec3>& q, int k);

// The pivots: for every run of consecutive K above `threshold`, the index of its maximum; a
// sharp reversal gives a plateau of equal maxima (all 180 degrees), of which the middle one
// is taken (the actual turn).
std::vector<std::size_t> pivotIndices(const std::vector<double>& k, double threshold);

// Speed over time (mm/s) on the box-filtered path, for plots.
struct TimeValue {
  double t = 0.0;
  double value = 0.0;
};
std::vector<TimeValue> speedOverTime(const std::vector<double>& t, const std::vector<Vec3>& p,
                                     double filterStepS);

}  // namespace fivrs::sim::motion
