#pragma once
// The figures fivrs-bench reports (INTERFACES.md): each a named measurement with its unit, which
// direction is better, and a note saying what was measured against which peer.
#include <QString>
#include <functional>
#include <optional>
#include <vector>

namespace fivrs::bench {

struct Figure {
  std::optional<double> value;  // empty when it could not be measured here (note says why)
  QString unit;
  QString better;  // "lower" or "higher"
  QString note;
};

// What a figure needs from the machine: headless figures also run without an X display.
enum class Needs { Display, Nothing };

struct Benchmark {
  QString name;
  std::function<Figure()> run;
  Needs needs = Needs::Display;
};

// Registered by each bench_*.cpp; main() runs those matching --filter.
std::vector<Benchmark>& registry();
struct Register {
  Register(const QString& name, std::function<Figure()> run, Needs needs = Needs::Display) {
    registry().push_back({name, std::move(run), needs});
  }
};

double median(std::vector<double> v);
// ../shared/data/RELATIVE beside the project, or under $FIVRS_SHARED_DATA_DIR; empty if missing.
QString sharedData(const QString& relative);
double percentile(std::vector<double> v, double p);

}  // namespace fivrs::bench
