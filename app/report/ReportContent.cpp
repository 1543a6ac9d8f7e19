#include "ReportContent.h"

#include "sim/metrics/ScalarMetrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fivrs::report {

namespace {

constexpr std::size_t kMaxPlotPoints = 2000;
constexpr double kInf = std::numeric_limits<double>::infinity();

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// Every step-th sample, keeping each bin's extreme so that a short force peak is not lost.
void appendDecimated(Series& s, const std::vector<double>& t, const std::vector<double>& v, bool keepMax) {
  const std::size_t n = std::min(t.size(), v.size());
  const std::size_t step = std::max<std::size_t>(1, (n + kMaxPlotPoints - 1) / kMaxPlotPoints);
  for (std::size_t start = 0; start < n; start += step) {
    std::size_t pick = start;
    for (std::size_t i = start; i < std::min(n, start + step); ++i)
      if (keepMax ? v[i] > v[pick] : v[i] < v[pick]) pick = i;
    s.time.push_back(t[pick]);
    s.value.push_back(v[pick]);
  }
}

Series forceSeries(const recording::Recording& rec) {
  Series s{"Force on the burr", "N", {}, {}};
  std::vector<double> t, v;
  for (const recording::WrenchSample& w : rec.wrenches) {
    t.push_back(w.time);
    v.push_back(norm(w.force));
  }
  appendDecimated(s, t, v, true);
  return s;
}

// The nearest critical structure's distance over time (gaps where it was not yet known).
Series distanceSeries(const recording::Recording& rec) {
  Series s{"Distance to the nearest critical structure", "mm", {}, {}};
  const recording::CriticalDistanceSeries& cd = rec.criticalDistance;
  std::vector<double> t, v;
  for (std::size_t r = 0; r < cd.time.size(); ++r) {
    double best = kInf;
    for (std::size_t c = 0; c < cd.segments.size(); ++c) best = std::min(best, double(cd.at(r, c)));
    if (!std::isfinite(best)) continue;
    t.push_back(cd.time[r]);
    v.push_back(best);
  }
  appendDecimated(s, t, v, false);
  return s;
}

Series removedSeries(const recording::Recording& rec) {
  Series s{"Volume removed", "mm\u00b3", {}, {}};
  const double voxel = rec.meta.geometry.spacing[0] * rec.meta.geometry.spacing[1] * rec.meta.geometry.spacing[2];
  std::vector<double> t, v;
  // Removals net of undo: restorations count back at their time.
  std::size_t r = 0, u = 0;
  long long count = 0;
  while (r < rec.removals.size() || u < rec.restorations.size()) {
    const bool takeRemoval =
        u >= rec.restorations.size() || (r < rec.removals.size() && rec.removals[r].time <= rec.restorations[u].time);
    const double time = takeRemoval ? rec.removals[r++].time : rec.restorations[u++].time;
    count += takeRemoval ? 1 : -1;
    t.push_back(time);
    v.push_back(double(count) * voxel);
  }
  appendDecimated(s, t, v, true);
  return s;
}

int structureColumn(const recording::Recording& rec, const std::string& name) {
  const auto& names = rec.criticalDistance.segments;
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : int(it - names.begin());
}

// The closest distance of column `c` within [from, to], or `fallback` without distances there.
double closestBetween(const recording::Recording& rec, int c, double from, double to, double fallback) {
  if (c < 0) return fallback;
  const auto& cd = rec.criticalDistance;
  const auto lo = std::lower_bound(cd.time.begin(), cd.time.end(), from);
  double best = kInf;
  for (auto it = lo; it != cd.time.end() && *it <= to; ++it)
    best = std::min(best, double(cd.at(std::size_t(it - cd.time.begin()), std::size_t(c))));
  return std::isfinite(best) ? best : fallback;
}

std::vector<CriticalEvent> criticalEvents(const recording::Recording& rec) {
  std::vector<CriticalEvent> out;
  std::vector<std::pair<std::string, std::size_t>> open;  // structure -> index in out
  const double end = rec.endTime();
  for (const recording::RecordedEvent& e : rec.events) {
    if (e.kind == "warning_enter") {
      out.push_back({e.time, e.value, "warning", e.number, 0.0});
      open.emplace_back(e.value, out.size() - 1);
    } else if (e.kind == "warning_leave") {
      const auto it = std::find_if(open.begin(), open.end(), [&](const auto& o) { return o.first == e.value; });
      if (it == open.end()) continue;
      CriticalEvent& w = out[it->second];
      w.durationS = e.time - w.timeS;
      w.closestMm = closestBetween(rec, structureColumn(rec, w.structure), w.timeS, e.time, w.closestMm);
      open.erase(it);
    } else if (e.kind == "critical_violation") {
      out.push_back({e.time, e.value, "violation", closestBetween(rec, structureColumn(rec, e.value), e.time, e.time, 0.0), 0.0});
    }
  }
  for (const auto& [name, index] : open) {  // still inside the margin when the session ended
    CriticalEvent& w = out[index];
    w.durationS = end - w.timeS;
    w.closestMm = closestBetween(rec, structureColumn(rec, name), w.timeS, end, w.closestMm);
  }
  return out;
}

std::vector<StructureSummary> structureSummaries(const recording::Recording& rec, const sim::SessionMetrics& m,
                                                 const std::vector<CriticalEvent>& events) {
  std::vector<StructureSummary> out;
  for (const recording::SegmentInfo& s : rec.meta.segments) {
    if (!s.critical) continue;
    StructureSummary x{s.name, kInf, 0.0, 0, 0};
    const int c = structureColumn(rec, s.name);
    const auto& cd = rec.criticalDistance;
    for (std::size_t r = 0; c >= 0 && r < cd.time.size(); ++r)
      if (double(cd.at(r, std::size_t(c))) < x.closestMm) {
        x.closestMm = cd.at(r, std::size_t(c));
        x.closestAtS = cd.time[r];
      }
    for (const CriticalEvent& e : events) x.warnings += e.structure == s.name && e.what == "warning";
    for (const sim::SegmentRemoval& r : m.removed)
      if (r.name == s.name) x.voxelsRemoved = r.voxels;
    out.push_back(x);
  }
  return out;
}

}  // namespace

std::vector<MetricRow> metricRows(const sim::SessionMetrics& m) {
  std::vector<MetricRow> rows;
  for (const sim::ScalarMetric& x : sim::scalarMetrics(m)) rows.push_back({x.title, x.unit, x.value, {}});
  return rows;
}

ReportContent buildReportContent(const recording::Recording& rec, const sim::SessionMetrics& m) {
  ReportContent c;
  c.participant = rec.meta.participant;
  c.anatomy = rec.meta.anatomy;
  c.sessionId = rec.meta.sessionId;
  c.dateUtc = rec.meta.createdUtc;
  c.durationS = rec.endTime();
  c.metrics = metricRows(m);
  for (const sim::SegmentRemoval& r : m.removed)
    if (r.voxels > 0) c.removedBySegment.push_back(r);
  c.series = {forceSeries(rec), distanceSeries(rec), removedSeries(rec)};
  c.events = criticalEvents(rec);
  c.structures = structureSummaries(rec, m, c.events);
  if (rec.criticalDistance.segments.empty() && !c.structures.empty())
    c.notes.push_back("This recording has no critical_distance data (made before it was recorded): "
                      "closest distances are those of the warnings only.");
  return c;
}

void addReferences(ReportContent& content, const std::vector<sim::SessionMetrics>& references) {
  content.referenceSessions = references.size();
  if (references.empty()) return;
  std::vector<std::vector<MetricRow>> rows;
  for (const sim::SessionMetrics& m : references) rows.push_back(metricRows(m));
  for (std::size_t i = 0; i < content.metrics.size(); ++i) {
    std::vector<double> v;
    for (const auto& r : rows)
      if (i < r.size() && std::isfinite(r[i].value)) v.push_back(r[i].value);
    if (v.empty()) continue;
    std::sort(v.begin(), v.end());
    const double median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    content.metrics[i].reference = ReferenceRange{v.front(), median, v.back(), v.size()};
  }
}

}  // namespace fivrs::report
