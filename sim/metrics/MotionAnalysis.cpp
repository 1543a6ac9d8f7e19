#include "MotionAnalysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "MetricsVec.h"

namespace fivrs::sim::motion {

using namespace mvec;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

// Indices [first, last) of the samples with t in [t0, t1].
std::pair<std::size_t, std::size_t> window(const std::vector<double>& t, double t0, double t1) {
  const auto lo = std::lower_bound(t.begin(), t.end(), t0);
  const auto hi = std::upper_bound(lo, t.end(), t1);
  return {std::size_t(lo - t.begin()), std::size_t(hi - t.begin())};
}

// The point of the polyline's first n samples at time `at` (clamped to its ends).
Vec3 pointAt(const std::vector<double>& t, const std::vector<Vec3>& p, std::size_t n, double at) {
  if (at <= t[0]) return p[0];
  if (at >= t[n - 1]) return p[n - 1];
  const std::size_t i = std::size_t(std::upper_bound(t.begin(), t.begin() + long(n), at) - t.begin());
  const double dt = t[i] - t[i - 1];
  return dt > 0 ? lerp(p[i - 1], p[i], (at - t[i - 1]) / dt) : p[i];
}

}  // namespace

Track boxFilter(const std::vector<double>& t, const std::vector<Vec3>& v, double step) {
  Track out;
  const std::size_t n = std::min(t.size(), v.size());
  if (n == 0 || !(step > 0)) return out;
  const double t0 = t.front();
  // The epsilon keeps samples on exact multiples of the step (1 ms ticks, 10 ms bins) in the
  // bin they start, whatever the rounding of t - t0.
  auto binOf = [&](double ti) { return static_cast<long long>(std::floor((ti - t0) / step + 1e-6)); };
  std::size_t i = 0;
  while (i < n) {
    const long long bin = binOf(t[i]);
    double st = 0;
    Vec3 sv{0, 0, 0};
    std::size_t j = i;
    for (; j < n && binOf(t[j]) == bin; ++j) {
      st += t[j];
      sv = add(sv, v[j]);
    }
    const double count = double(j - i);
    const bool trailing = j == n;
    if (!trailing || t[j - 1] - t[i] >= 0.5 * step || out.t.empty()) {
      out.t.push_back(st / count);
      out.v.push_back(scale(sv, 1.0 / count));
    }
    i = j;
  }
  return out;
}

Track differentiate(const Track& x) {
  Track d;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double dt = x.t[i + 1] - x.t[i];
    if (!(dt > 0)) continue;
    d.t.push_back(0.5 * (x.t[i] + x.t[i + 1]));
    d.v.push_back(scale(sub(x.v[i + 1], x.v[i]), 1.0 / dt));
  }
  return d;
}

double meanRate(const Track& x, double t0, double t1) {
  const auto [lo, hi] = window(x.t, t0, t1);
  if (hi < lo + 2) return 0.0;
  double sum = 0;
  for (std::size_t i = lo; i + 1 < hi; ++i) sum += norm(sub(x.v[i + 1], x.v[i]));
  const double span = x.t[hi - 1] - x.t[lo];
  return span > 0 ? sum / span : 0.0;
}

double meanCurvature(const Track& p, double t0, double t1, double minSpeed) {
  auto [lo, hi] = window(p.t, t0, t1);
  lo = std::max<std::size_t>(lo, 1);
  hi = std::min(hi, p.size() == 0 ? 0 : p.size() - 1);
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = lo; i < hi; ++i) {
    const double dtA = p.t[i] - p.t[i - 1], dtB = p.t[i + 1] - p.t[i];
    if (!(dtA > 0) || !(dtB > 0)) continue;
    const Vec3 vA = scale(sub(p.v[i], p.v[i - 1]), 1.0 / dtA);
    const Vec3 vB = scale(sub(p.v[i + 1], p.v[i]), 1.0 / dtB);
    const Vec3 vel = scale(add(vA, vB), 0.5);
    const Vec3 acc = scale(sub(vB, vA), 2.0 / (dtA + dtB));
    const double speed = norm(vel);
    if (speed < minSpeed || speed <= 0) continue;
    sum += norm(cross(vel, acc)) / (speed * speed * speed);
    ++count;
  }
  return count ? sum / double(count) : kNaN;
}

double pathLength(const std::vector<double>& t, const std::vector<Vec3>& p, double t0, double t1) {
  const std::size_t n = std::min(t.size(), p.size());
  if (n < 2 || !(t1 > t0)) return 0.0;
  const auto lo = std::size_t(std::upper_bound(t.begin(), t.begin() + long(n), t0) - t.begin());
  const auto hi = std::size_t(std::lower_bound(t.begin() + long(lo), t.begin() + long(n), t1) - t.begin());
  // Interior samples strictly inside (t0, t1), plus the interpolated ends.
  Vec3 prev = pointAt(t, p, n, t0);
  double sum = 0;
  for (std::size_t i = lo; i < hi; ++i) {
    sum += norm(sub(p[i], prev));
    prev = p[i];
  }
  return sum + norm(sub(pointAt(t, p, n, t1), prev));
}

Track resampleByArcLength(const Track& p, double stepMm) {
  Track out;
  if (p.size() == 0 || !(stepMm > 0)) return out;
  out.t.push_back(p.t[0]);
  out.v.push_back(p.v[0]);
  double carried = 0;  // arc length walked since the last emitted point
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double len = norm(sub(p.v[i + 1], p.v[i]));
    double at = stepMm - carried;  // where on this segment the next point falls
    while (at <= len) {
      const double f = at / len;
      out.t.push_back(p.t[i] + f * (p.t[i + 1] - p.t[i]));
      out.v.push_back(lerp(p.v[i], p.v[i + 1], f));
      at += stepMm;
    }
    carried = len - (at - stepMm);
  }
  if (carried >= 0.5 * stepMm) {
    out.t.push_back(p.t.back());
    out.v.push_back(p.v.back());
  }
  return out;
}

std::vector<double> kCosineDeg(const std::vector<Vec3>& q, int k) {
  std::vector<double> out(q.size(), kNaN);
  if (k < 1) return out;
  const std::size_t kk = std::size_t(k);
  for (std::size_t i = kk; i + kk < q.size(); ++i) {
    const Vec3 a = sub(q[i], q[i - kk]), b = sub(q[i], q[i + kk]);
    const double na = norm(a), nb = norm(b);
    if (na <= 0 || nb <= 0) continue;
    const double c = std::clamp(dot(a, b) / (na * nb), -1.0, 1.0);
    out[i] = 180.0 - std::acos(c) * 180.0 / kPi;
  }
  return out;
}

std::vector<std::size_t> pivotIndices(const std::vector<double>& k, double threshold) {
  constexpr double kTieDeg = 1e-6;
  std::vector<std::size_t> pivots;
  std::size_t i = 0;
  while (i < k.size()) {
    if (!(k[i] > threshold)) {  // NaN is never a pivot
      ++i;
      continue;
    }
    std::size_t end = i;
    double best = k[i];
    while (end < k.size() && k[end] > threshold) best = std::max(best, k[end++]);
    // The first and last index of the plateau of maxima; its middle is the turn.
    std::size_t first = end, last = i;
    for (std::size_t j = i; j < end; ++j)
      if (k[j] >= best - kTieDeg) {
        first = std::min(first, j);
        last = j;
      }
    pivots.push_back((first + last) / 2);
    i = end;
  }
  return pivots;
}

std::vector<TimeValue> speedOverTime(const std::vector<double>& t, const std::vector<Vec3>& p,
                                     double filterStepS) {
  const Track v = differentiate(boxFilter(t, p, filterStepS));
  std::vector<TimeValue> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back({v.t[i], norm(v.v[i])});
  return out;
}

}  // namespace fivrs::sim::motion
