#include "SessionNaming.h"

#include <QDateTime>
#include <QDir>

#include <cstdio>

#include "RecordingSchema.h"

namespace fivrs::recording {

std::string batchFileName(const std::string& sessionId, int index) {
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "_%04d.h5", index);
  return sessionId + suffix;
}

std::string defaultSessionId() {
  return QDateTime::currentDateTimeUtc().toString("yyyyMMdd-HHmmss").toStdString();
}

std::string sanitizeSessionId(const std::string& id) {
  std::string out;
  for (char c : id) {
    const bool keep = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '_' || c == '-';
    out += keep ? c : '-';
  }
  // A leading dot would hide the files; an empty id would make "_0000.h5".
  if (out.empty() || out[0] == '.') out = "session" + out;
  return out;
}

std::string unusedSessionId(const std::string& folder, const std::string& wanted) {
  const QDir dir(QString::fromStdString(folder));
  std::string id = wanted;
  for (int n = 2;; ++n) {
    const QString pattern = QString::fromStdString(id) + "_*.h5";
    if (dir.entryList({pattern}, QDir::Files | QDir::Hidden | QDir::System).isEmpty()) return id;
    id = wanted + "-" + std::to_string(n);
  }
}

}  // namespace fivrs::recording
