#include "StudyTable.h"

#include <QDir>
#include <QDirIterator>
#include <QFileInfo>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <stdexcept>

#include "io/recording/SessionReader.h"
#include "io/replay/RecordingMetrics.h"
#include "sim/metrics/SessionMetrics.h"

namespace fivrs::cli {

namespace {

// Splits one CSV record (RFC 4180, quotes doubled inside quoted fields). A quoted field may hold
// line breaks: *complete is false when the record goes on on the next line.
std::vector<std::string> splitCsv(const std::string& line, bool* complete) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') fields.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else fields.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  *complete = !quoted;
  return fields;
}

std::string trimmed(std::string s) {
  const auto space = [](unsigned char c) { return std::isspace(c) != 0; };
  s.erase(s.begin(), std::find_if_not(s.begin(), s.end(), space));
  s.erase(std::find_if_not(s.rbegin(), s.rend(), space).base(), s.end());
  return s;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

}  // namespace

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<StudySession> findStudySessions(const std::string& dir) {
  const QFileInfo root(QString::fromStdString(dir));
  if (!root.isDir()) throw std::runtime_error("'" + dir + "' is not a folder; study needs the folder holding the recordings");
  std::vector<QString> folders{root.absoluteFilePath()};
  QDirIterator it(root.absoluteFilePath(), QDir::Dirs | QDir::NoDotAndDotDot, QDirIterator::Subdirectories);
  while (it.hasNext()) folders.push_back(it.next());
  std::sort(folders.begin(), folders.end());
  std::vector<StudySession> sessions;
  for (const QString& folder : folders) {
    if (QDir(folder).entryList({"*.h5"}, QDir::Files).isEmpty()) continue;
    for (const std::string& id : recording::listSessions(folder.toStdString()))
      sessions.push_back({folder.toStdString(), id});
  }
  return sessions;
}

std::map<std::string, std::string> readParticipantGroups(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the participants file '" + path + "'");
  std::map<std::string, std::string> groups;
  int participantColumn = -1, groupColumn = -1;
  std::string line, record;
  int lineNumber = 0, recordLine = 0;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (record.empty()) recordLine = lineNumber;
    record += record.empty() ? line : "\n" + line;
    bool complete = true;
    const std::vector<std::string> fields = splitCsv(record, &complete);
    if (!complete) continue;
    record.clear();
    if (fields.size() == 1 && trimmed(fields[0]).empty()) continue;  // blank line
    if (participantColumn < 0) {
      for (std::size_t c = 0; c < fields.size(); ++c) {
        const std::string name = lower(trimmed(fields[c]));
        if (name == "participant") participantColumn = int(c);
        if (name == "group") groupColumn = int(c);
      }
      if (participantColumn < 0 || groupColumn < 0)
        throw std::runtime_error(path + ": the first line must name the columns participant and group (it is '" +
                                 line + "')");
      continue;
    }
    const auto needed = std::size_t(std::max(participantColumn, groupColumn));
    if (fields.size() <= needed)
      throw std::runtime_error(path + ":" + std::to_string(recordLine) + ": " + std::to_string(fields.size()) +
                               " field(s), the participant and group columns need " + std::to_string(needed + 1));
    const std::string participant = trimmed(fields[std::size_t(participantColumn)]);
    if (participant.empty()) throw std::runtime_error(path + ":" + std::to_string(recordLine) + ": no participant");
    groups[participant] = trimmed(fields[std::size_t(groupColumn)]);
  }
  if (!record.empty()) throw std::runtime_error(path + ":" + std::to_string(recordLine) + ": a quote is never closed");
  if (participantColumn < 0) throw std::runtime_error(path + " is empty; it needs the columns participant and group");
  return groups;
}

StudyRow studyRow(const StudySession& session, const std::map<std::string, std::string>& groups,
                  std::vector<std::string>* warnings) {
  const recording::Recording r = recording::readRecording(session.folder, session.sessionId);
  for (const std::string& w : r.warnings) warnings->push_back(session.sessionId + ": " + w);
  const auto group = groups.find(r.meta.participant);
  if (!groups.empty() && group == groups.end())
    warnings->push_back(session.sessionId + ": participant '" + r.meta.participant +
                        "' is not in the participants file; its group is left empty");
  StudyRow row;
  // Recordings have no trial number yet: the column is there, empty, for tables to be merged.
  row.fixed = {{"session_id", r.meta.sessionId},
               {"participant", r.meta.participant},
               {"group", group == groups.end() ? std::string() : group->second},
               {"anatomy", r.meta.anatomy},
               {"trial", std::string()},
               {"start_utc", r.meta.createdUtc}};
  row.metrics = sim::computeSessionMetrics(recording::metricsInput(r)).summaryRows();
  return row;
}

std::string studyCsv(const std::vector<StudyRow>& rows) {
  std::vector<std::string> header{"session_id", "participant", "group", "anatomy", "trial", "start_utc"};
  const std::size_t fixedColumns = header.size();
  for (const StudyRow& row : rows)
    for (const auto& m : row.metrics)
      if (std::find(header.begin() + std::ptrdiff_t(fixedColumns), header.end(), m.first) == header.end())
        header.push_back(m.first);
  std::string out;
  for (std::size_t c = 0; c < header.size(); ++c) out += (c ? "," : "") + csvField(header[c]);
  out += "\n";
  for (const StudyRow& row : rows) {
    std::map<std::string, std::string> values(row.fixed.begin(), row.fixed.end());
    for (const auto& m : row.metrics) values.emplace(m.first, m.second);
    for (std::size_t c = 0; c < header.size(); ++c) {
      const auto v = values.find(header[c]);
      out += (c ? "," : "") + csvField(v == values.end() ? std::string() : v->second);
    }
    out += "\n";
  }
  return out;
}

}  // namespace fivrs::cli
