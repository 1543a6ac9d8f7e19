#include "GazeExport.h"

#include <cmath>

namespace fivrs::sim {

namespace {
using Json = nlohmann::ordered_json;
Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
}  // namespace

Json gazeJson(const GazeMetrics& g) {
  Json j;
  j["samples"] = g.samples;
  j["valid_samples"] = g.validSamples;
  j["fixation_count"] = g.fixations.size();
  j["mean_fixation_s"] = number(g.meanFixationS());
  Json fixations = Json::array();
  for (const Fixation& f : g.fixations)
    fixations.push_back({{"start", f.start},
                         {"duration", f.duration},
                         {"position", {f.x, f.y}},
                         {"segment", f.segmentName.empty() ? Json(nullptr) : Json(f.segmentName)}});
  j["fixations"] = fixations;
  j["blink_count"] = g.blinks.size();
  Json blinks = Json::array();
  for (const Blink& b : g.blinks) blinks.push_back({{"start", b.start}, {"duration", b.duration}});
  j["blinks"] = blinks;
  Json dwell = Json::object();
  for (const auto& [name, seconds] : g.dwellS) dwell[name] = seconds;
  j["dwell_s"] = dwell;
  Json mean = Json::object(), unit = Json::object();
  for (const PupilSeries& p : g.pupils) {
    mean[std::to_string(p.eye)] = number(p.mean);
    unit[std::to_string(p.eye)] = p.millimetres ? "mm" : "px";
  }
  j["pupil_diameter_mean"] = mean;
  j["pupil_diameter_unit"] = unit;
  j["notes"] = g.notes;
  return j;
}

std::vector<std::pair<std::string, std::string>> gazeSummaryRows(const GazeMetrics& g, std::string (*format)(double)) {
  std::vector<std::pair<std::string, std::string>> rows{
      {"gaze_samples", std::to_string(g.samples)},
      {"gaze_fixations", std::to_string(g.fixations.size())},
      {"gaze_mean_fixation_s", format(g.meanFixationS())},
      {"gaze_blinks", std::to_string(g.blinks.size())}};
  for (const PupilSeries& p : g.pupils)
    rows.emplace_back("pupil_diameter_mean_" + std::string(p.millimetres ? "mm" : "px") + ":" + std::to_string(p.eye),
                      format(p.mean));
  for (const auto& [name, seconds] : g.dwellS) rows.emplace_back("dwell_s:" + name, format(seconds));
  return rows;
}

}  // namespace fivrs::sim
