#pragma once
// The session's scalar skill metrics as people read them: a title, a unit and how many decimals
// are worth showing. One list for every view that shows them side by side (the Metrics dock's
// summary table, the session report), so their names, units and order cannot drift apart.
#include <string>
#include <vector>

#include "SessionMetrics.h"

namespace fivrs::sim {

struct ScalarMetric {
  std::string title;  // "Path length"
  std::string unit;   // "mm", "s", "N"; empty for a count (what it counts is in the title)
  double value = 0;
  int decimals = 0;   // what a table shows
};

// Procedure and drilling time, path length, mean velocity / acceleration / jerk, strokes, mean and
// maximum force, volume removed, critical violations and warnings, in that order.
std::vector<ScalarMetric> scalarMetrics(const SessionMetrics& metrics);

}  // namespace fivrs::sim
