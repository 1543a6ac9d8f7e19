#include "MetricsCommand.h"

#include <cmath>
#include <iostream>

#include "CliFail.h"
#include "io/replay/RecordingMetrics.h"
#include "io/recording/SessionReader.h"

const char* const kMetricsUsage =
    "  metrics REC [--json | --csv]        skill metrics of a recording (times, path, strokes, force...)\n";

using fivrs::cli::fail;

int runMetrics(const std::vector<std::string>& args) {
  std::string rec;
  bool json = false, csv = false;
  for (const std::string& a : args) {
    if (a == "--json") json = true;
    else if (a == "--csv") csv = true;
    else if (!a.empty() && a[0] == '-') return fail("unknown option '" + a + "' for metrics; see fivrs-cli --help");
    else if (rec.empty()) rec = a;
    else return fail("metrics takes one REC (got '" + rec + "' and '" + a + "')");
  }
  if (rec.empty()) return fail("metrics needs REC, a recording folder or file");
  if (json && csv) return fail("metrics prints --json or --csv, not both");
  const fivrs::recording::Recording recording = fivrs::recording::readRecording(rec);
  for (const std::string& w : recording.warnings) std::cerr << "warning: " << w << "\n";
  const fivrs::sim::SessionMetrics m = fivrs::sim::computeSessionMetrics(fivrs::recording::metricsInput(recording));
  // Also in the JSON (gaze.notes); here for the text and CSV forms, which have no place for them.
  if (m.gaze)
    for (const std::string& n : m.gaze->notes) std::cerr << "note: gaze: " << n << "\n";
  if (json) {
    std::cout << m.toJson() << "\n";
  } else if (csv) {
    std::cout << m.toCsv();
  } else {
    // For a reader: the summary section of the CSV, one "metric: value" per line.
    const std::string summary = m.summaryCsv();
    std::size_t start = summary.find('\n') + 1;  // skip the header
    while (start < summary.size()) {
      const std::size_t end = summary.find('\n', start);
      std::string line = summary.substr(start, end - start);
      const std::size_t comma = line.find(',');
      if (comma != std::string::npos) line = line.substr(0, comma) + ": " + line.substr(comma + 1);
      std::cout << line << "\n";
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  return 0;
}
