#pragma once
// One session report, end to end: the recording read, its metrics, the reference sessions'
// metrics, the removed-volume pictures (two views, when OpenGL is available), the PDF written.
// `fivrs-cli report` and the Metrics dock's Report button both call this.
#include <string>
#include <vector>

namespace fivrs::report {

struct ReportRequest {
  std::string recording;   // a recording folder or file
  std::string references;  // optional: a folder of reference sessions (searched recursively)
  std::string anatomy;     // optional: the recording's anatomy, when it is not next to it
  std::string out;         // FILE.pdf
};

struct ReportOutcome {
  bool ok = false;
  std::string error;                  // when !ok: what went wrong and what to do
  std::vector<std::string> warnings;  // what the report lacks and why (no pictures, a reference skipped)
  std::size_t pages = 0;
};

// Needs a QGuiApplication (the PDF's fonts). Never throws.
ReportOutcome writeSessionReport(const ReportRequest& request);

// The recording sessions under `folder`, each as a path readRecording() takes: every folder
// holding .h5 files, once per session in it (folder/SESSION_0000.h5 picks the session).
std::vector<std::string> findSessions(const std::string& folder);

}  // namespace fivrs::report
