#include "MetricsCommand.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "CliFail.h"
#include "io/replay/ExpertReference.h"
#include "io/replay/RecordingMetrics.h"
#include "io/recording/SessionReader.h"

const char* const kMetricsUsage =
    "  metrics REC [--json | --csv] [--reference EXPERT.nrrd]\n"
    "                                      skill metrics of a recording (times, path, strokes, force...);\n"
    "                                      with a reference, its final product against the expert cavity\n";

using fivrs::cli::fail;

namespace {

// The final product for a reader: one "metric: value" line each, as the summary above it.
void printFinalProduct(const fivrs::sim::FinalProductScore& s) {
  char line[160];
  if (std::isfinite(s.dice)) std::snprintf(line, sizeof line, "final product dice: %.3f\n", s.dice);
  else std::snprintf(line, sizeof line, "final product dice: none (nothing removed, empty expert cavity)\n");
  std::cout << line;
  std::snprintf(line, sizeof line, "final product removed outside (mm3): %.2f\nexpert cavity volume (mm3): %.2f\n",
                s.removedOutsideMm3, s.expertVolumeMm3);
  std::cout << line;
  for (const auto& [name, mm] : s.closestCriticalMm) {
    std::snprintf(line, sizeof line, "closest approach (mm), %s: %.2f\n", name.c_str(), mm);
    std::cout << line;
  }
}

}  // namespace

int runMetrics(const std::vector<std::string>& args) {
  std::string rec, referencePath;
  bool json = false, csv = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--reference") {
      if (i + 1 >= args.size()) return fail("--reference needs a value, an EXPERT.nrrd made by fivrs-cli reference");
      referencePath = args[++i];
    } else if (a == "--json") json = true;
    else if (a == "--csv") csv = true;
    else if (!a.empty() && a[0] == '-') return fail("unknown option '" + a + "' for metrics; see fivrs-cli --help");
    else if (rec.empty()) rec = a;
    else return fail("metrics takes one REC (got '" + rec + "' and '" + a + "')");
  }
  if (rec.empty()) return fail("metrics needs REC, a recording folder or file");
  if (json && csv) return fail("metrics prints --json or --csv, not both");
  if (csv && !referencePath.empty())
    return fail("the final product (--reference) is printed with --json or as text, not in the CSV");
  const fivrs::recording::Recording recording = fivrs::recording::readRecording(rec);
  for (const std::string& w : recording.warnings) std::cerr << "warning: " << w << "\n";
  std::optional<fivrs::sim::FinalProductScore> finalProduct;
  if (!referencePath.empty()) {
    try {
      const auto reference = fivrs::recording::loadExpertReference(referencePath);
      finalProduct = fivrs::recording::finalProductOf(recording, *reference, referencePath);
    } catch (const std::runtime_error& e) {
      return fail(e.what());  // "<EXPERT.nrrd>: what is wrong; what to do"
    }
    if (!json)
      for (const std::string& n : finalProduct->notes) std::cerr << "note: final product: " << n << "\n";
  }
  const fivrs::sim::SessionMetrics m = fivrs::sim::computeSessionMetrics(fivrs::recording::metricsInput(recording));
  // Also in the JSON (gaze.notes); here for the text and CSV forms, which have no place for them.
  if (m.gaze)
    for (const std::string& n : m.gaze->notes) std::cerr << "note: gaze: " << n << "\n";
  if (json && finalProduct) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(m.toJson());
    j["final_product"] = nlohmann::ordered_json::parse(finalProduct->toJson());
    std::cout << j.dump(2) << "\n";
  } else if (json) {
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
    if (finalProduct) printFinalProduct(*finalProduct);
  }
  return 0;
}
