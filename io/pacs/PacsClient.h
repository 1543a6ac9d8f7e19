#pragma once
// The workstation as a DICOM client of one PACS: C-ECHO, C-FIND at patient / study / series
// level, retrieval of a study or series by C-GET or by C-MOVE to our own storage SCP, and C-STORE
// of files. DCMTK's DcmSCU speaks the protocol; this class picks the services and the keys, keeps
// received files in an IncomingFolder (complete series only ever shown as whole) and turns every
// failure into a sentence naming the server and what to do.
//
// Threads: one call at a time per object; a call blocks until the server answered or the
// timeout passed, so a window runs it on a worker thread. Cancel and progress are thread-safe.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "PacsTypes.h"

namespace fivrs::pacs {

struct RetrieveRequest {
  std::string studyUid;
  std::string seriesUid;  // empty: the whole study
  bool move = false;      // C-MOVE to LocalAe::storagePort instead of C-GET
  std::string outFolder;  // series arrive in outFolder/<study UID>/<series UID>/
  // After each file: files received so far and how many the server listed (-1: unknown). Called
  // on the retrieving thread, or the storage SCP's for a C-MOVE.
  std::function<void(int received, int expected)> progress;
  const std::atomic<bool>* cancel = nullptr;  // set to stop; what arrived stays incomplete
};

class PacsClient {
 public:
  PacsClient(PacsServer server, LocalAe local);

  const PacsServer& server() const { return server_; }
  const LocalAe& local() const { return local_; }

  // C-ECHO ("Test" in the servers dialog). False with *error.
  bool echo(std::string* error);
  // C-FIND with the query's filters at its level. A series query without a study UID asks for
  // the matching studies first, then their series (as hierarchical servers require).
  bool find(const PacsQuery& query, std::vector<PacsRecord>* results, std::string* error);
  // C-GET or C-MOVE of a study or one series into request.outFolder (IncomingFolder.h). The
  // result lists each series, complete or not; ok only when all are.
  RetrieveResult retrieve(const RetrieveRequest& request);
  // C-STORE of DICOM files (a SEG, a series) in their own transfer syntax. False with *error when
  // no association could be made; files the server refused are counted and listed in *result.
  bool store(const std::vector<std::string>& files, StoreResult* result, std::string* error);

 private:
  bool findAt(const PacsQuery& query, std::vector<PacsRecord>* results, std::string* error);

  PacsServer server_;
  LocalAe local_;
};

}  // namespace fivrs::pacs
