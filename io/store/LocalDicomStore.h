#pragma once
// The workstation's local DICOM store: every series received from a PACS (retrieved or pushed)
// or imported from files, listed across restarts with its patient, study, file count, state and
// folder. Received files live under ROOT/<study UID>/<series UID>/ (io/pacs/IncomingFolder.h);
// imported ones stay where they are and only their entry is kept. The index is SQLite (Qt SQL,
// ROOT/index.sqlite), written in transactions; it is only a cache of the folders: a damaged
// index is set aside and rebuilt from them, so no failure can lose a received study.
//
// Threads: one thread per object (Qt SQL connections belong to the thread that opened them).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fivrs::store {

struct StoredSeries {
  std::string studyUid, seriesUid;
  std::string patientName, patientId, studyDate, studyDescription;
  std::string modality, seriesDescription;
  int files = 0;
  bool complete = true;
  std::string folder;
  std::string source;    // "pacs ORTHANC@host:port", "push CALLINGAE", "import"
  int64_t addedMs = 0;   // ms since the epoch
  bool owned = false;    // the files are inside the store (deleting the study deletes them)
};

class LocalDicomStore {
 public:
  // Opens ROOT's index, creating ROOT and the index when absent. A damaged index is renamed
  // "index.sqlite.damaged-<ms>" and rebuilt from the folders (*warning says so). Null with
  // *error when ROOT cannot be created or written.
  static std::unique_ptr<LocalDicomStore> open(const std::string& root, std::string* error,
                                               std::string* warning = nullptr);
  ~LocalDicomStore();
  LocalDicomStore(const LocalDicomStore&) = delete;
  LocalDicomStore& operator=(const LocalDicomStore&) = delete;

  const std::string& root() const { return root_; }

  // Adds or updates the series in FOLDER (its patient and study read from one of its files;
  // the file count is what the folder holds). False with *error when FOLDER holds no DICOM.
  bool addSeries(const std::string& folder, bool complete, const std::string& source, std::string* error);
  // Series of a folder tree (an import): each series under FOLDER, by its files' headers.
  bool addFolder(const std::string& folder, const std::string& source, std::string* error);
  // addFolder in two steps, so a window reads the headers on a worker thread: scanFolder
  // touches no index (any thread), add() writes what it found (the store's thread).
  static std::vector<StoredSeries> scanFolder(const std::string& folder, const std::string& source, std::string* error);
  bool add(const std::vector<StoredSeries>& series, std::string* error);
  // True for a path inside ROOT (its series are the store's own, never re-listed as imports).
  bool contains(const std::string& path) const;

  // Every series, newest study date first, then patient, study and series.
  std::vector<StoredSeries> series() const;
  // Deletes a study's entries and, for the series inside the store, their files.
  bool removeStudy(const std::string& studyUid, std::string* error);
  // Forgets every entry and lists the folders under ROOT again (entries of imports are lost).
  bool rebuild(std::string* error);

 private:
  explicit LocalDicomStore(std::string root);
  bool openDatabase(std::string* error);
  bool upsert(const StoredSeries& s, std::string* error);

  std::string root_;
  std::string connection_;  // Qt SQL connection name, unique per store
};

}  // namespace fivrs::store
