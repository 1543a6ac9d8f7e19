#pragma once
// What the workstation says to a PACS and hears back: the servers (the remote AE and our own),
// the query a user types, the records a C-FIND answers, what a retrieval brought home.
// Plain data; the DIMSE work is PacsClient's (DCMTK's dcmnet does the protocol).
#include <cstdint>
#include <string>
#include <vector>

namespace fivrs::pacs {

// A remote application entity: "AET@HOST:PORT" on the command line (INTERFACES.md).
struct PacsServer {
  std::string aeTitle;
  std::string host;
  uint16_t port = 0;
  std::string text() const { return aeTitle + "@" + host + ":" + std::to_string(port); }
};

// "AET@HOST:PORT" -> server; false with *error saying what is wrong with `text`.
bool parsePacsServer(const std::string& text, PacsServer* server, std::string* error);
// DICOM AE titles: 1-16 characters of the default repertoire, no backslash or control
// characters, not only spaces. "" when `title` is fine, else what is wrong.
std::string aeTitleProblem(const std::string& title);

// The workstation's own side of an association.
struct LocalAe {
  std::string aeTitle = "FIVRS";
  uint16_t storagePort = 0;    // our storage SCP (C-MOVE destination, pushes); 0: none
  int timeoutSeconds = 30;     // connect, association and each DIMSE message
};

enum class QueryLevel { Patient, Study, Series };
const char* levelName(QueryLevel level);  // "patient", "study", "series"
bool parseLevel(const std::string& text, QueryLevel* level);

// The filters of a C-FIND; empty fields are not filtered on. Names may use DICOM wildcards
// ("SMITH*"); dates are YYYYMMDD or a range YYYYMMDD-YYYYMMDD (either end open).
struct PacsQuery {
  QueryLevel level = QueryLevel::Study;
  std::string patientName, patientId, birthDate;
  std::string studyDate, modality, accessionNumber, description;
  std::string studyUid, seriesUid;
};

// One answer of a C-FIND, at its level (fields a level does not have stay empty).
struct PacsRecord {
  QueryLevel level = QueryLevel::Study;
  std::string patientName, patientId, birthDate;
  std::string studyUid, studyDate, accessionNumber;
  std::string seriesUid, modality, description;  // description: the study's or the series'
  int instances = -1;                            // -1: the server did not say
};

// One series of a retrieval: where its files are and whether all of them arrived. An incomplete
// series is kept apart (RetrieveResult::incompleteFolder) and never shown as whole.
struct RetrievedSeries {
  std::string seriesUid;
  std::string studyUid;  // "" for a series expected and never seen
  int files = 0;
  int expected = -1;  // what the server listed; -1: unknown
  bool complete = false;
  std::string folder;
};

struct RetrieveResult {
  bool ok = false;     // every series complete
  std::string error;   // why not ("" when ok)
  bool cancelled = false;
  int files = 0;       // in complete series
  std::vector<RetrievedSeries> series;
};

struct StoreResult {
  int sent = 0, failed = 0;
  std::vector<std::string> problems;  // one line per file the server refused
};

}  // namespace fivrs::pacs
