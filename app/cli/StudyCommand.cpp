#include "StudyCommand.h"

#include <QDir>
#include <QFileInfo>
#include <QSaveFile>

#include <iostream>
#include <map>

#include "CliFail.h"
#include "StudyTable.h"

const char* const kStudyUsage =
    "  study DIR --out FILE.csv [--participants P.csv]\n"
    "                                      one row per recorded session under DIR: participant, group\n"
    "                                      (from P.csv: participant,group), anatomy, every metric\n";

using fivrs::cli::fail;

int runStudy(const std::vector<std::string>& args) {
  std::string dir, out, participants;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--out" || a == "--participants") {
      if (i + 1 >= args.size()) return fail(a + " needs a file name");
      (a == "--out" ? out : participants) = args[++i];
    } else if (!a.empty() && a[0] == '-') {
      return fail("unknown option '" + a + "' for study; see fivrs-cli --help");
    } else if (dir.empty()) {
      dir = a;
    } else {
      return fail("study takes one DIR (got '" + dir + "' and '" + a + "')");
    }
  }
  if (dir.empty()) return fail("study needs DIR, the folder holding the recordings");
  if (out.empty()) return fail("study needs --out FILE.csv");
  if (QFileInfo(QString::fromStdString(out)).suffix().toLower() != "csv")
    return fail("study writes CSV: --out must end in .csv (got '" + out + "')");

  const std::map<std::string, std::string> groups =
      participants.empty() ? std::map<std::string, std::string>{} : fivrs::cli::readParticipantGroups(participants);
  const std::vector<fivrs::cli::StudySession> sessions = fivrs::cli::findStudySessions(dir);
  std::vector<fivrs::cli::StudyRow> rows;
  for (const fivrs::cli::StudySession& s : sessions) {
    std::vector<std::string> warnings;
    try {
      rows.push_back(fivrs::cli::studyRow(s, groups, &warnings));
    } catch (const std::exception& e) {
      // One unreadable session must not cost the cohort's table: it is named and left out.
      std::cerr << "warning: session " << s.sessionId << " in " << s.folder << " is left out: " << e.what() << "\n";
    }
    for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
  }
  if (rows.empty()) return fail("no readable recorded session under '" + dir + "' (a session is a folder of <session>_NNNN.h5 files)");

  QSaveFile file(QString::fromStdString(out));
  const std::string csv = fivrs::cli::studyCsv(rows);
  if (!file.open(QIODevice::WriteOnly) || file.write(csv.data(), qint64(csv.size())) != qint64(csv.size()) ||
      !file.commit())
    return fail("cannot write '" + out + "': " + file.errorString().toStdString());
  std::cout << rows.size() << " session(s) of " << sessions.size() << " in " << out << "\n";
  return rows.size() == sessions.size() ? 0 : 1;
}
