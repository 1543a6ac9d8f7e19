// fivrs-bench [--json] [--filter REGEX]: runs the benchmarks and prints one JSON object.
// Hidden: fivrs-bench --measure-load PATH is the child process of import_peak_memory_ratio
// (bench_import.cpp): it loads PATH and prints its peak memory increase, nothing else.
#include <QApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "Benchmark.h"
#include "widgets/VtkBridgeWidget.h"

namespace fivrs::bench {

std::vector<Benchmark>& registry() {
  static std::vector<Benchmark> r;
  return r;
}

double median(std::vector<double> v) { return percentile(std::move(v), 50.0); }

int measureLoadPeak(const char* path);  // bench_import.cpp

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = p / 100.0 * double(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - double(lo));
}

}  // namespace fivrs::bench

int main(int argc, char** argv) {
  // Before QApplication: the child measures the memory of a load and must not start a GUI.
  if (argc == 3 && std::string(argv[1]) == "--measure-load") return fivrs::bench::measureLoadPeak(argv[2]);
  // Without an X display the headless figures (drilling, import) still run; the others say why not.
  const bool haveDisplay = !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
  if (!haveDisplay) qputenv("QT_QPA_PLATFORM", "offscreen");
  fivrs::VtkBridgeWidget::installDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QString filter;
  bool json = false;
  const QStringList args = app.arguments();
  for (int i = 1; i < args.size(); ++i) {
    if (args[i] == "--json") json = true;
    else if (args[i] == "--filter" && i + 1 < args.size()) filter = args[++i];
    else if (args[i] == "--help" || args[i] == "-h") {
      std::cout << "usage: fivrs-bench [--json] [--filter REGEX]\nfigures:\n";
      for (const auto& b : fivrs::bench::registry()) std::cout << "  " << b.name.toStdString() << "\n";
      return 0;
    } else {
      std::cerr << "error: unknown argument '" << args[i].toStdString() << "'; see fivrs-bench --help\n";
      return 2;
    }
  }
  const QRegularExpression re(filter);
  if (!re.isValid()) {
    std::cerr << "error: --filter '" << filter.toStdString() << "' is not a valid regular expression: "
              << re.errorString().toStdString() << "\n";
    return 2;
  }
  QJsonObject out;
  for (const auto& b : fivrs::bench::registry()) {
    if (!filter.isEmpty() && !re.match(b.name).hasMatch()) continue;
    const fivrs::bench::Figure f =
        haveDisplay || b.needs == fivrs::bench::Needs::Nothing
            ? b.run()
            : fivrs::bench::Figure{std::nullopt, "", "", "not measured: needs an X display (run under xvfb-run)"};
    QJsonObject o{{"unit", f.unit}, {"better", f.better}, {"note", f.note}};
    o["value"] = f.value ? QJsonValue(*f.value) : QJsonValue();
    out[b.name] = o;
    if (!json) std::cerr << b.name.toStdString() << ": " << (f.value ? QString::number(*f.value).toStdString() : "n/a")
                         << " " << f.unit.toStdString() << "  (" << f.note.toStdString() << ")\n";
  }
  std::cout << QJsonDocument(out).toJson(json ? QJsonDocument::Indented : QJsonDocument::Compact).toStdString();
  return 0;
}
