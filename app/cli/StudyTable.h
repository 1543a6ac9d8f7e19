#pragma once
// The study table (fivrs-cli study, INTERFACES.md): one row per recorded session found under a
// folder, with who (the pseudonym and the group the participants file gives it), on what anatomy,
// when, and every metric of `fivrs-cli metrics --json`, flattened (SessionMetrics::summaryRows),
// each its own column. The metrics are computed exactly as `metrics` computes them.
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace fivrs::cli {

// One recorded session: the batch files of one session id in one folder.
struct StudySession {
  std::string folder;
  std::string sessionId;
};

// Every session in DIR and the folders below it, sorted by folder then id. Throws
// std::runtime_error when DIR is not a folder.
std::vector<StudySession> findStudySessions(const std::string& dir);

// participant -> group from a CSV with (at least) the columns participant and group, in any
// order, header first. Throws std::runtime_error naming the file and the line that is wrong.
std::map<std::string, std::string> readParticipantGroups(const std::string& path);

struct StudyRow {
  std::vector<std::pair<std::string, std::string>> fixed;    // session_id ... start_utc
  std::vector<std::pair<std::string, std::string>> metrics;  // summaryRows()
};

// Reads the session and computes its metrics; the reader's warnings are appended to *warnings.
// Throws what readRecording throws.
StudyRow studyRow(const StudySession& session, const std::map<std::string, std::string>& groups,
                  std::vector<std::string>* warnings);

// The CSV (RFC 4180): the fixed columns, then the union of the rows' metric names in order of
// first appearance; a metric a session lacks (a segment another anatomy has) is empty.
std::string studyCsv(const std::vector<StudyRow>& rows);

// One CSV field, quoted when it holds a comma, a quote or a line break.
std::string csvField(const std::string& text);

}  // namespace fivrs::cli
