#include "ReportCommand.h"

#include <QGuiApplication>

#include <cstdlib>
#include <iostream>
#include <memory>

#include "CliFail.h"
#include "app/report/SessionReport.h"

const char* const kReportUsage =
    "  report REC [--reference DIR] [--anatomy PATH] --out FILE.pdf\n"
    "                                      a PDF report of the session: metrics (against the reference\n"
    "                                      sessions under DIR), plots, removed volume, critical events\n";

using fivrs::cli::fail;

int runReport(const std::vector<std::string>& args) {
  fivrs::report::ReportRequest request;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool hasValue = i + 1 < args.size();
    if (a == "--out" || a == "--reference" || a == "--anatomy") {
      if (!hasValue) return fail(a + " needs a value; see fivrs-cli --help");
      (a == "--out" ? request.out : a == "--reference" ? request.references : request.anatomy) = args[++i];
    } else if (!a.empty() && a[0] == '-') {
      return fail("unknown option '" + a + "' for report; see fivrs-cli --help");
    } else if (request.recording.empty()) {
      request.recording = a;
    } else {
      return fail("report takes one REC (got '" + request.recording + "' and '" + a + "')");
    }
  }
  if (request.recording.empty()) return fail("report needs REC, a recording folder or file");
  if (request.out.empty()) return fail("report needs --out FILE.pdf");

  // The PDF's text needs Qt's fonts, so a QGuiApplication; without an X display, Qt's offscreen
  // platform (the removed-volume pictures then say that they need one).
  std::unique_ptr<QGuiApplication> app;
  if (!QCoreApplication::instance()) {
    if (!std::getenv("DISPLAY") && !std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
    static int argc = 1;
    static char name[] = "fivrs-cli";
    static char* argv[] = {name, nullptr};
    app = std::make_unique<QGuiApplication>(argc, argv);
  }
  const fivrs::report::ReportOutcome outcome = fivrs::report::writeSessionReport(request);
  for (const std::string& w : outcome.warnings) std::cerr << "warning: " << w << "\n";
  if (!outcome.ok) return fail(outcome.error);
  std::cout << request.out << "\n";
  return 0;
}
