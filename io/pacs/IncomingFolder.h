#pragma once
// Where received DICOM objects go, for C-GET (PacsClient) and for C-STORE into our storage SCP
// (C-MOVE, pushes) alike: each object is written under ROOT/.incoming/<series UID>/ (to a
// temporary name, then renamed, so a file is either whole or absent), and when the transfer ends
// each series moves to ROOT/<study UID>/<series UID>/ if all of it arrived, or to
// ROOT/.incomplete/<series UID>/ if not (folders named by UIDs: the local store's index can be
// rebuilt from the folders alone). The DICOM loader skips folders whose name starts with a dot, so an incomplete
// series is never shown as whole, and a series already in ROOT is only ever added to.
//
// Threads: write() may be called from any thread (the SCP's); finish() from one.
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "PacsTypes.h"

class DcmDataset;

namespace fivrs::pacs {

class IncomingFolder {
 public:
  explicit IncomingFolder(std::string root);

  const std::string& root() const { return root_; }

  // Writes one received object in `transferSyntax` (a UID; the one it arrived in). False with
  // *error (the file, the reason: "no space left on the device" for a full disk); nothing half
  // written stays behind.
  bool write(DcmDataset& dataset, const std::string& transferSyntax, std::string* error);

  // Files received so far, per series.
  std::map<std::string, int> received() const;
  int receivedTotal() const;

  // Ends the transfer: a series is complete when `transferOk` and (where the server said how
  // many it has, in `expected`) every one of them arrived. Series that were expected and never
  // arrived are listed too, incomplete, with 0 files. Clears the counts.
  std::vector<RetrievedSeries> finish(const std::map<std::string, int>& expected, bool transferOk);

 private:
  std::string root_;
  mutable std::mutex mutex_;
  std::map<std::string, int> received_;
  std::map<std::string, std::string> studyOf_;  // series -> study
  int serial_ = 0;  // temporary names
};

}  // namespace fivrs::pacs
