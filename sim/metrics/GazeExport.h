#pragma once
// The `gaze` object of `fivrs-cli metrics --json` and the gaze rows of the metrics CSV, apart
// from MetricsExport.cpp so the drilling metrics' export stays as it is. Internal to fivrs_sim
// (nlohmann is a private dependency).
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

#include "GazeAnalysis.h"

namespace fivrs::sim {

// {"samples": n, "valid_samples": n, "fixation_count": n, "mean_fixation_s": s,
//  "fixations": [{"start": s, "duration": s, "position": [x, y], "segment": "name" | null}],
//  "blink_count": n, "blinks": [{"start": s, "duration": s}], "dwell_s": {"segment": s},
//  "pupil_diameter_mean": {"0": v, "1": v}, "pupil_diameter_unit": {"0": "mm" | "px"},
//  "notes": ["what limits the segment figures", ...]}
nlohmann::ordered_json gazeJson(const GazeMetrics& g);

// "metric,value" rows: gaze_samples, gaze_fixations, gaze_mean_fixation_s, gaze_blinks,
// pupil_diameter_mean:<eye>, dwell_s:<segment>. `format` writes a number as the CSV does.
std::vector<std::pair<std::string, std::string>> gazeSummaryRows(const GazeMetrics& g,
                                                                 std::string (*format)(double));

}  // namespace fivrs::sim
