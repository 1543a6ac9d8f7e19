#pragma once
// What a session report says, gathered from a recording and its metrics (and, optionally, the
// metrics of reference sessions such as attendings'), before anything is drawn: plain data that
// the PDF writer lays out and that tests check without reading a PDF.
#include <optional>
#include <string>
#include <vector>

#include "io/recording/Recording.h"
#include "sim/metrics/FinalProduct.h"
#include "sim/metrics/SessionMetrics.h"

namespace fivrs::report {

// Where a metric of this session lies against the reference sessions.
struct ReferenceRange {
  double min = 0, median = 0, max = 0;
  std::size_t sessions = 0;
};

struct MetricRow {
  std::string name;  // what a reader reads: "Path length"
  std::string unit;  // "mm", "s", "" (a count)
  double value = 0;
  std::optional<ReferenceRange> reference;  // with reference sessions that have the metric
};

// A time series for a plot, decimated to at most a few thousand points.
struct Series {
  std::string title, unit;
  std::vector<double> time;
  std::vector<double> value;
};

// One critical structure: how close the burr came, when, and what happened near it.
struct StructureSummary {
  std::string name;
  double closestMm = 0;   // burr surface to the structure at its closest (+inf: never known)
  double closestAtS = 0;  // session time of that approach
  std::size_t warnings = 0;
  long long voxelsRemoved = 0;  // violations: the structure's own voxels drilled away
};

// A critical-structure event: a warning entered (with the closest distance until it was left) or
// the structure's voxels cut.
struct CriticalEvent {
  double timeS = 0;
  std::string structure;
  std::string what;       // "warning" or "violation"
  double closestMm = 0;   // the closest distance during the warning (violations: 0 or less)
  double durationS = 0;   // how long the warning lasted (0 for a violation)
};

struct ReportContent {
  std::string participant, anatomy, sessionId, dateUtc;
  double durationS = 0;
  std::vector<MetricRow> metrics;
  std::vector<sim::SegmentRemoval> removedBySegment;  // segments with something removed
  std::vector<Series> series;                         // force, nearest critical distance, volume
  std::vector<StructureSummary> structures;
  std::vector<CriticalEvent> events;
  std::size_t referenceSessions = 0;
  // Against the cavity at least half of the reference sessions on this anatomy removed
  // (io/replay/ExpertReference.h); empty without such sessions.
  std::optional<sim::FinalProductScore> finalProduct;
  std::size_t finalProductSessions = 0;
  std::vector<std::string> notes;  // what the reader should know (references skipped...)
};

// Everything but the references.
ReportContent buildReportContent(const recording::Recording& recording, const sim::SessionMetrics& metrics);

// Fills each row's reference range from the reference sessions' metrics.
void addReferences(ReportContent& content, const std::vector<sim::SessionMetrics>& references);

// The scalar metrics a report shows, in order, for one session (sim/metrics/ScalarMetrics.h).
std::vector<MetricRow> metricRows(const sim::SessionMetrics& metrics);

}  // namespace fivrs::report
