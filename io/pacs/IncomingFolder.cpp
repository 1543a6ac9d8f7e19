#include "IncomingFolder.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcxfer.h>
#include <sys/statvfs.h>

#include <filesystem>
#include <set>

namespace fs = std::filesystem;

namespace fivrs::pacs {
namespace {

// UIDs are digits and dots; anything else (a broken sender) must not reach a path.
std::string safeName(const std::string& uid) {
  std::string s;
  for (char c : uid) s += (std::isdigit(static_cast<unsigned char>(c)) || c == '.') ? c : '_';
  if (s.empty() || s == "." || s == "..") s = "unknown";
  return s;
}

std::string text(DcmDataset& d, const DcmTagKey& tag) {
  OFString v;
  return d.findAndGetOFString(tag, v).good() ? std::string(v.c_str()) : std::string();
}

bool diskNearlyFull(const fs::path& folder) {
  struct statvfs s {};
  return statvfs(folder.c_str(), &s) == 0 && double(s.f_bavail) * double(s.f_frsize) < 1024.0 * 1024.0;
}

// Moves every file of `from` into `to` (replacing same names) and removes `from`.
int moveFiles(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to, ec);
  int n = 0;
  for (fs::directory_iterator it(from, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code fec;
    if (!it->is_regular_file(fec)) continue;
    fs::rename(it->path(), to / it->path().filename(), fec);
    if (!fec) ++n;
  }
  fs::remove(from, ec);
  return n;
}

}  // namespace

IncomingFolder::IncomingFolder(std::string root) : root_(std::move(root)) {}

bool IncomingFolder::write(DcmDataset& dataset, const std::string& transferSyntax, std::string* error) {
  const std::string series = safeName(text(dataset, DCM_SeriesInstanceUID));
  const std::string study = safeName(text(dataset, DCM_StudyInstanceUID));
  const std::string sop = safeName(text(dataset, DCM_SOPInstanceUID));
  const fs::path folder = fs::path(root_) / ".incoming" / series;
  int serial = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    serial = ++serial_;
  }
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) {
    *error = "cannot create the folder '" + folder.string() + "': " + ec.message() + "; check the permissions and free space of '" + root_ + "'";
    return false;
  }
  const fs::path part = folder / ("." + std::to_string(serial) + ".part");
  const fs::path final = folder / (sop + ".dcm");
  E_TransferSyntax xfer = DcmXfer(transferSyntax.c_str()).getXfer();
  if (xfer == EXS_Unknown) xfer = dataset.getOriginalXfer();
  if (xfer == EXS_Unknown) xfer = EXS_LittleEndianExplicit;
  DcmFileFormat file(&dataset, OFTrue);
  const OFCondition cond = file.saveFile(part.c_str(), xfer, EET_ExplicitLength, EGL_recalcGL, EPD_noChange, 0, 0, EWM_createNewMeta);
  if (cond.bad()) {
    fs::remove(part, ec);
    *error = "cannot write '" + final.string() + "': " +
             (diskNearlyFull(folder) ? std::string("the disk is full; free some space and retrieve again") : std::string(cond.text()));
    return false;
  }
  fs::rename(part, final, ec);
  if (ec) {
    fs::remove(part, ec);
    *error = "cannot write '" + final.string() + "': " + ec.message();
    return false;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ++received_[series];
  studyOf_[series] = study;
  return true;
}

std::map<std::string, int> IncomingFolder::received() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return received_;
}

int IncomingFolder::receivedTotal() const {
  std::lock_guard<std::mutex> lock(mutex_);
  int n = 0;
  for (const auto& [series, count] : received_) n += count;
  return n;
}

std::vector<RetrievedSeries> IncomingFolder::finish(const std::map<std::string, int>& expected, bool transferOk) {
  std::map<std::string, int> received;
  std::map<std::string, std::string> studyOf;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    received.swap(received_);
    studyOf.swap(studyOf_);
  }
  std::set<std::string> all;
  for (const auto& [s, n] : received) all.insert(s);
  for (const auto& [s, n] : expected) all.insert(safeName(s));
  std::vector<RetrievedSeries> out;
  const fs::path incoming = fs::path(root_) / ".incoming";
  for (const std::string& uid : all) {
    RetrievedSeries r;
    r.seriesUid = uid;
    if (const auto st = studyOf.find(uid); st != studyOf.end()) r.studyUid = st->second;
    r.files = received.count(uid) ? received.at(uid) : 0;
    if (const auto e = expected.find(uid); e != expected.end()) r.expected = e->second;
    r.complete = transferOk && r.files > 0 && (r.expected < 0 || r.files >= r.expected);
    if (r.files > 0) {
      const fs::path to = r.complete ? fs::path(root_) / r.studyUid / uid : fs::path(root_) / ".incomplete" / uid;
      moveFiles(incoming / uid, to);
      r.folder = to.string();
    }
    // A series now whole leaves no stale part of an earlier, cut-short retrieval behind.
    std::error_code rec;
    if (r.complete) fs::remove_all(fs::path(root_) / ".incomplete" / uid, rec);
    out.push_back(r);
  }
  std::error_code ec;
  fs::remove(incoming, ec);  // only when empty
  return out;
}

}  // namespace fivrs::pacs
