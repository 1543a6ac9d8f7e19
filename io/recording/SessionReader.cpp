#include "SessionReader.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <set>
#include <stdexcept>

#include "Hdf5Util.h"
#include "MetadataIo.h"
#include "RecordingFileReader.h"

namespace fivrs::recording {

namespace {

struct FileEntry {
  std::string path;
  FileMetadata meta;
};

FileEntry inspect(const std::string& path) {
  bool interrupted = false;
  H5::H5File f = openRecordingFile(path, &interrupted);
  try {
    return {path, readMetadata(f)};
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": cannot read /metadata (" + hdf5ErrorText(e) + ")");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

std::vector<std::string> h5FilesIn(const QDir& dir) {
  std::vector<std::string> out;
  for (const QString& name : dir.entryList({"*.h5"}, QDir::Files, QDir::Name))
    out.push_back(dir.filePath(name).toStdString());
  return out;
}

// Every readable recording file in `dir`; the others are listed in *skipped with the reason.
std::vector<FileEntry> inspectFolder(const QDir& dir, std::vector<std::string>* skipped) {
  std::vector<FileEntry> entries;
  for (const std::string& p : h5FilesIn(dir)) {
    try {
      entries.push_back(inspect(p));
    } catch (const std::runtime_error& e) {
      skipped->push_back(e.what());
    }
  }
  return entries;
}

std::string joined(const std::vector<std::string>& parts, const char* separator) {
  std::string s;
  for (const std::string& p : parts) s += (s.empty() ? "" : separator) + p;
  return s;
}

void checkSameAnatomy(const FileEntry& first, const FileEntry& other) {
  const RecordingMetadata& a = first.meta.meta;
  const RecordingMetadata& b = other.meta.meta;
  if (a.anatomySha256 != b.anatomySha256 || a.geometry.dims != b.geometry.dims)
    throw std::runtime_error(other.path + ": anatomy (" + b.anatomy + ", sha256 " + b.anatomySha256 +
                             ") differs from the session's first file " + first.path + " (" + a.anatomy + ")");
}

void checkEventIndices(Recording& r) {
  for (std::size_t n = 0; n < r.removals.size(); ++n) {
    const uint64_t expected = n == 0 ? 0 : r.removals[n - 1].eventIndex + 1;
    if (r.removals[n].eventIndex != expected) {
      r.warnings.push_back("voxels_removed/event_index jumps from " + std::to_string(expected) + " to " +
                           std::to_string(r.removals[n].eventIndex) + ": removals are missing (a disk error?)");
      return;
    }
  }
}

}  // namespace

std::vector<RecordedState> Recording::states() const {
  const std::size_t n = std::min({drillPoses.size(), burrPoses.size(), wrenches.size()});
  std::vector<RecordedState> out(n);
  for (std::size_t r = 0; r < n; ++r)
    out[r] = {drillPoses[r].time, drillPoses[r].pose, burrPoses[r].pose, wrenches[r].force, wrenches[r].torque};
  return out;
}

double Recording::endTime() const {
  double t = 0.0;
  if (!drillPoses.empty()) t = std::max(t, drillPoses.back().time);
  if (!burrPoses.empty()) t = std::max(t, burrPoses.back().time);
  if (!wrenches.empty()) t = std::max(t, wrenches.back().time);
  if (!removals.empty()) t = std::max(t, removals.back().time);
  if (!restorations.empty()) t = std::max(t, restorations.back().time);
  if (!events.empty()) t = std::max(t, events.back().time);
  if (!burrChanges.empty()) t = std::max(t, burrChanges.back().time);
  for (const sim::GazeSample& g : gaze) t = std::max(t, g.time);
  for (const sim::PupilSample& p : pupil) t = std::max(t, p.time);
  return t;
}

RecordingMetadata readRecordingMetadata(const std::string& file, int* fileIndex) {
  QuietHdf5Errors quiet;
  FileEntry e = inspect(file);
  if (fileIndex) *fileIndex = e.meta.fileIndex;
  return e.meta.meta;
}

std::vector<std::string> listSessions(const std::string& folder) {
  QuietHdf5Errors quiet;
  std::vector<std::string> skipped;
  std::set<std::string> ids;
  for (const FileEntry& e : inspectFolder(QDir(QString::fromStdString(folder)), &skipped)) ids.insert(e.meta.meta.sessionId);
  return {ids.begin(), ids.end()};
}

std::vector<std::string> anatomyCandidates(const Recording& recording, const std::vector<std::string>& folders) {
  std::vector<std::string> out;
  const std::string name = recording.meta.anatomy;
  // Only a plain file name can be looked for (demo and DICOM anatomies are not files).
  if (name.empty() || name.find('/') != std::string::npos || name.rfind("demo:", 0) == 0) return out;
  std::vector<QString> where;
  for (const std::string& f : folders) where.push_back(QString::fromStdString(f));
  if (!recording.files.empty()) {
    const QDir dir = QFileInfo(QString::fromStdString(recording.files.front())).absoluteDir();
    where.push_back(dir.absolutePath());
    QDir parent = dir;
    if (parent.cdUp()) where.push_back(parent.absolutePath());
  }
  where.push_back(QDir::currentPath());
  for (const QString& folder : where) {
    const QString candidate = QDir(folder).absoluteFilePath(QString::fromStdString(name));
    const std::string path = QDir::cleanPath(candidate).toStdString();
    if (QFileInfo(candidate).isFile() && std::find(out.begin(), out.end(), path) == out.end()) out.push_back(path);
  }
  return out;
}

Recording readRecording(const std::string& path, const std::string& sessionId) {
  QuietHdf5Errors quiet;
  const QFileInfo info(QString::fromStdString(path));
  if (!info.exists()) throw std::runtime_error(path + ": no such file or folder");
  std::string wanted = sessionId;
  std::vector<std::string> skipped;
  std::vector<FileEntry> all;
  if (info.isDir()) {
    all = inspectFolder(QDir(info.filePath()), &skipped);
    std::set<std::string> ids;
    for (const FileEntry& e : all) ids.insert(e.meta.meta.sessionId);
    if (ids.empty())
      throw std::runtime_error(path + ": no FIVRS recording here" + (skipped.empty() ? "" : " (" + joined(skipped, "; ") + ")"));
    if (wanted.empty() && ids.size() > 1)
      throw std::runtime_error(path + ": holds " + std::to_string(ids.size()) + " sessions (" +
                               joined({ids.begin(), ids.end()}, ", ") + "); name one file of the session to read");
    if (wanted.empty()) wanted = *ids.begin();
  } else {
    const FileEntry chosen = inspect(path);  // a bad file named explicitly is an error
    if (wanted.empty()) wanted = chosen.meta.meta.sessionId;
    if (wanted != chosen.meta.meta.sessionId)
      throw std::runtime_error(path + ": belongs to session " + chosen.meta.meta.sessionId + ", not " + wanted);
    all = inspectFolder(info.absoluteDir(), &skipped);
  }

  std::vector<FileEntry> entries;
  for (FileEntry& e : all)
    if (e.meta.meta.sessionId == wanted) entries.push_back(std::move(e));
  if (entries.empty()) throw std::runtime_error(path + ": no files of session " + wanted);
  std::sort(entries.begin(), entries.end(),
            [](const FileEntry& a, const FileEntry& b) { return a.meta.fileIndex < b.meta.fileIndex; });

  Recording out;
  out.meta = entries.front().meta.meta;
  for (const std::string& s : skipped) out.warnings.push_back("skipped " + s);
  if (entries.front().meta.fileIndex != 0)
    out.warnings.push_back("session " + wanted + " starts at file_index " + std::to_string(entries.front().meta.fileIndex) +
                           ": earlier files are missing");
  for (std::size_t n = 0; n < entries.size(); ++n) {
    const FileEntry& e = entries[n];
    if (n > 0) {
      const int previous = entries[n - 1].meta.fileIndex;
      if (e.meta.fileIndex == previous)
        throw std::runtime_error(e.path + ": file_index " + std::to_string(previous) + " also in " + entries[n - 1].path);
      if (e.meta.fileIndex != previous + 1)
        out.warnings.push_back("session " + wanted + ": no file with file_index " + std::to_string(previous + 1));
      checkSameAnatomy(entries.front(), e);
    }
    bool interrupted = false;
    H5::H5File f = openRecordingFile(e.path, &interrupted);
    if (interrupted)
      out.warnings.push_back(e.path + " was not closed (still being written, or the recorder was killed); read up to its last flush");
    readFileRows(f, e.path, out.meta, out);
    out.files.push_back(e.path);
  }
  checkEventIndices(out);
  // A gaze sample that came later than the recorder waited for is in the next file.
  const auto byTime = [](const auto& a, const auto& b) { return a.time < b.time; };
  std::stable_sort(out.gaze.begin(), out.gaze.end(), byTime);
  std::stable_sort(out.pupil.begin(), out.pupil.end(), byTime);
  return out;
}

}  // namespace fivrs::recording
