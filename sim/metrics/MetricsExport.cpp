// JSON and CSV forms of SessionMetrics. The JSON keys follow INTERFACES.md (`fivrs-cli metrics
// --json`, and `removed` as `fivrs-cli drill` prints it); the CSV is for spreadsheets and R.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "GazeExport.h"
#include "SessionMetrics.h"

namespace fivrs::sim {

namespace {

using Json = nlohmann::ordered_json;

// NaN ("no data in this stroke") is null in JSON, as in pandas' to_json.
Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json strokeJson(const StrokeMetrics& s) {
  return Json{{"start_s", s.startS},
              {"end_s", s.endS},
              {"duration_s", s.durationS()},
              {"path_length_mm", s.pathLengthMm},
              {"mean_velocity_mm_s", s.meanVelocityMmS},
              {"mean_acceleration_mm_s2", s.meanAccelerationMmS2},
              {"mean_jerk_mm_s3", s.meanJerkMmS3},
              {"mean_curvature_per_mm", number(s.meanCurvaturePerMm)},
              {"mean_force_n", number(s.meanForceN)},
              {"force_axis_angle_deg", number(s.meanForceAxisAngleDeg)},
              {"voxels_removed", s.voxelsRemoved}};
}

Json metricsJson(const SessionMetrics& m) {
  Json j;
  j["procedure_time_s"] = m.procedureTimeS;
  j["drilling_time_s"] = m.drillingTimeS;
  Json periods = Json::array();
  for (const auto& [a, b] : m.drillingPeriods) periods.push_back({a, b});
  j["drilling_periods"] = periods;
  j["path_length_mm"] = m.pathLengthMm;
  j["mean_velocity_mm_s"] = m.meanVelocityMmS;
  j["mean_acceleration_mm_s2"] = m.meanAccelerationMmS2;
  j["mean_jerk_mm_s3"] = m.meanJerkMmS3;
  j["stroke_count"] = m.strokeCount();
  Json strokes = Json::array();
  for (const auto& s : m.strokes) strokes.push_back(strokeJson(s));
  j["strokes"] = strokes;
  j["mean_force_n"] = m.meanForceN;
  j["max_force_n"] = m.maxForceN;
  // Like `fivrs-cli drill`: only the segments something was (net) removed from.
  Json removed = Json::object();
  for (const auto& r : m.removed)
    if (r.voxels != 0) removed[r.name] = {{"voxels", r.voxels}, {"volume_mm3", r.volumeMm3}};
  j["removed"] = removed;
  j["removed_volume_mm3"] = m.removedVolumeMm3;
  j["critical_violations"] = m.criticalViolations;
  j["warnings"] = m.warnings;
  Json burrs = Json::object();
  for (const auto& [label, f] : m.burrTimeFractions) burrs[label] = f;
  j["burr_time_fractions"] = burrs;
  if (m.gaze) j["gaze"] = gazeJson(*m.gaze);
  return j;
}

std::string num(double v) {
  if (!std::isfinite(v)) return {};
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// RFC 4180: quote a field holding a separator, a quote or a line break.
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

using Rows = std::vector<std::pair<std::string, std::string>>;

Rows summaryRows(const SessionMetrics& m) {
  Rows rows{{"procedure_time_s", num(m.procedureTimeS)},
            {"drilling_time_s", num(m.drillingTimeS)},
            {"drilling_periods", std::to_string(m.drillingPeriods.size())},
            {"path_length_mm", num(m.pathLengthMm)},
            {"mean_velocity_mm_s", num(m.meanVelocityMmS)},
            {"mean_acceleration_mm_s2", num(m.meanAccelerationMmS2)},
            {"mean_jerk_mm_s3", num(m.meanJerkMmS3)},
            {"stroke_count", std::to_string(m.strokeCount())},
            {"mean_force_n", num(m.meanForceN)},
            {"max_force_n", num(m.maxForceN)},
            {"removed_volume_mm3", num(m.removedVolumeMm3)},
            {"critical_violations", std::to_string(m.criticalViolations)},
            {"warnings", std::to_string(m.warnings)}};
  // Every segment, zeros included: a table compares sessions row by row.
  for (const auto& r : m.removed) {
    rows.emplace_back("removed_voxels:" + r.name, std::to_string(r.voxels));
    rows.emplace_back("removed_mm3:" + r.name, num(r.volumeMm3));
  }
  for (const auto& [label, f] : m.burrTimeFractions) rows.emplace_back("burr_fraction:" + label, num(f));
  if (m.gaze)
    for (auto& row : gazeSummaryRows(*m.gaze, num)) rows.push_back(std::move(row));
  return rows;
}

constexpr const char* kStrokeHeader =
    "stroke,start_s,end_s,duration_s,path_length_mm,mean_velocity_mm_s,mean_acceleration_mm_s2,"
    "mean_jerk_mm_s3,mean_curvature_per_mm,mean_force_n,force_axis_angle_deg,voxels_removed";

std::string strokeRow(std::size_t index, const StrokeMetrics& s) {
  return std::to_string(index + 1) + "," + num(s.startS) + "," + num(s.endS) + "," +
         num(s.durationS()) + "," + num(s.pathLengthMm) + "," + num(s.meanVelocityMmS) + "," +
         num(s.meanAccelerationMmS2) + "," + num(s.meanJerkMmS3) + "," + num(s.meanCurvaturePerMm) +
         "," + num(s.meanForceN) + "," + num(s.meanForceAxisAngleDeg) + "," +
         std::to_string(s.voxelsRemoved);
}

// "metric,<label>..." with one row per metric.
std::string summaryTable(const std::vector<LabelledMetrics>& sessions) {
  // The union of the sessions' metric names, in order of first appearance.
  std::vector<Rows> perSession;
  std::vector<std::string> names;
  for (const auto& s : sessions) {
    perSession.push_back(s.metrics ? summaryRows(*s.metrics) : Rows{});
    for (const auto& row : perSession.back())
      if (std::find(names.begin(), names.end(), row.first) == names.end()) names.push_back(row.first);
  }
  std::string out = "metric";
  for (const auto& s : sessions) out += "," + field(s.label);
  out += "\n";
  for (const auto& name : names) {
    out += field(name);
    for (const auto& rows : perSession) {
      out += ",";
      for (const auto& [n, v] : rows)
        if (n == name) {
          out += v;
          break;
        }
    }
    out += "\n";
  }
  return out;
}

}  // namespace

std::string SessionMetrics::toJson(int indent) const { return metricsJson(*this).dump(indent); }

std::string SessionMetrics::summaryCsv() const { return summaryTable({{"value", this}}); }

std::vector<std::pair<std::string, std::string>> SessionMetrics::summaryRows() const {
  return ::fivrs::sim::summaryRows(*this);
}

std::string SessionMetrics::strokesCsv() const {
  std::string out = std::string(kStrokeHeader) + "\n";
  for (std::size_t i = 0; i < strokes.size(); ++i) out += strokeRow(i, strokes[i]) + "\n";
  return out;
}

std::string SessionMetrics::toCsv() const { return summaryCsv() + "\n" + strokesCsv(); }

std::string comparisonCsv(const std::vector<LabelledMetrics>& sessions) {
  std::string out = summaryTable(sessions) + "\nsession," + std::string(kStrokeHeader) + "\n";
  for (const auto& s : sessions) {
    if (!s.metrics) continue;
    for (std::size_t i = 0; i < s.metrics->strokes.size(); ++i)
      out += field(s.label) + "," + strokeRow(i, s.metrics->strokes[i]) + "\n";
  }
  return out;
}

std::string comparisonJson(const std::vector<LabelledMetrics>& sessions, int indent) {
  Json list = Json::array();
  for (const auto& s : sessions)
    list.push_back({{"label", s.label}, {"metrics", s.metrics ? metricsJson(*s.metrics) : Json()}});
  return Json{{"sessions", list}}.dump(indent);
}

}  // namespace fivrs::sim
