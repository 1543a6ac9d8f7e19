#pragma once
// The workstation's own storage SCP: accepts C-STORE (and C-ECHO) on LocalAe::storagePort and
// writes what arrives into an IncomingFolder. It serves a C-MOVE (PacsClient starts it, and
// decides afterwards which series are complete) or, with finishEachAssociation, pushes from a
// scanner or PACS: a series then counts as complete when the sender released its association
// normally, and as incomplete when the sender aborted or vanished.
//
// Threads: start() and stop() from one thread; DCMTK's listen loop runs on a thread of its own
// and calls the IncomingFolder and the progress callback there.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "IncomingFolder.h"
#include "PacsTypes.h"

namespace fivrs::pacs {

class StorageScp {
 public:
  StorageScp(LocalAe local, IncomingFolder& folder);
  ~StorageScp();  // stops

  // Called on the SCP's thread after each stored object, with the folder's total.
  void setProgress(std::function<void(int received)> progress) { progress_ = std::move(progress); }
  // Pushes: after each association, the series it brought are finished (moved out of .incoming)
  // and reported here.
  void setFinishEachAssociation(std::function<void(const std::vector<RetrievedSeries>&)> finished) {
    finished_ = std::move(finished);
  }

  // Opens the port (false with *error: port in use, not allowed) and starts accepting.
  bool start(std::string* error);
  // Returns after the association in progress (if any) ended and the port is closed.
  void stop();
  bool running() const { return thread_.joinable(); }

  // The first write error (disk full, permissions), "" if none.
  std::string writeError() const;
  // Associations accepted so far (tests: the C-MOVE arrived through us).
  int associations() const { return associations_.load(); }

 private:
  class Scp;
  friend class Scp;
  void stored(int total);
  void associationEnded(bool released);
  void setWriteError(const std::string& error);

  LocalAe local_;
  IncomingFolder& folder_;
  std::unique_ptr<Scp> scp_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<int> associations_{0};
  std::function<void(int)> progress_;
  std::function<void(const std::vector<RetrievedSeries>&)> finished_;
  mutable std::mutex mutex_;
  std::string writeError_;
};

}  // namespace fivrs::pacs
