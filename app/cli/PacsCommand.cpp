#include "PacsCommand.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <cctype>
#include <map>
#include <random>

#include "CliFail.h"
#include "io/DicomSegExport.h"
#include "io/pacs/PacsClient.h"

const char* const kPacsUsage =
    "  pacs echo|find|get|store --server AET@HOST:PORT [--aet OURS] [--port OURPORT] [--timeout S]\n"
    "       find --level patient|study|series [--patient-name P] [--patient-id I] [--birth-date D]\n"
    "            [--study-date YYYYMMDD[-YYYYMMDD]] [--modality M] [--accession A] [--description T]\n"
    "            [--study-uid U] [--series-uid S] [--json]\n"
    "       get --study-uid U [--series-uid S] [--move] --out DIR [--json]\n"
    "       store FILE|FOLDER... [--json]     send DICOM files (C-STORE)\n"
    "       store FILE.seg.nrrd --reference DICOM [--json]   send a segmentation as DICOM SEG of the\n"
    "            series in DICOM (a file or folder of it)\n";

using fivrs::cli::fail;
namespace pacs = fivrs::pacs;
namespace fs = std::filesystem;

namespace {

struct PacsArgs {
  std::string action;
  std::map<std::string, std::string> values;  // --option value
  bool json = false, move = false;
  std::vector<std::string> paths;
};

const std::vector<std::string> kValueOptions = {
    "--server", "--aet", "--port", "--timeout", "--level", "--patient-name", "--patient-id", "--birth-date",
    "--study-date", "--modality", "--accession", "--description", "--study-uid", "--series-uid", "--out",
    "--reference"};

bool parse(const std::vector<std::string>& args, PacsArgs* out, std::string* error) {
  if (args.empty()) {
    *error = "pacs needs an action: echo, find, get or store; see fivrs-cli --help";
    return false;
  }
  out->action = args[0];
  if (out->action != "echo" && out->action != "find" && out->action != "get" && out->action != "store") {
    *error = "unknown pacs action '" + out->action + "' (echo, find, get, store)";
    return false;
  }
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--json") out->json = true;
    else if (a == "--move") out->move = true;
    else if (std::find(kValueOptions.begin(), kValueOptions.end(), a) != kValueOptions.end()) {
      if (i + 1 >= args.size()) {
        *error = a + " needs a value";
        return false;
      }
      out->values[a] = args[++i];
    } else if (!a.empty() && a[0] == '-') {
      *error = "unknown option '" + a + "' for pacs " + out->action + "; see fivrs-cli --help";
      return false;
    } else {
      out->paths.push_back(a);
    }
  }
  return true;
}

std::string value(const PacsArgs& a, const std::string& option) {
  const auto it = a.values.find(option);
  return it == a.values.end() ? std::string() : it->second;
}

bool number(const std::string& text, int lo, int hi, int* out) {
  if (text.empty() || text.size() > 6 || !std::all_of(text.begin(), text.end(), ::isdigit)) return false;
  *out = std::stoi(text);
  return *out >= lo && *out <= hi;
}

// DICOM files under the given files and folders (hidden folders skipped, as the loader does).
std::vector<std::string> filesUnder(const std::vector<std::string>& paths, std::string* error) {
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
      continue;
    }
    if (!fs::is_directory(p, ec)) {
      *error = "cannot open '" + p + "': no such file or folder";
      return {};
    }
    std::vector<std::string> here;
    for (fs::recursive_directory_iterator it(p, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
         it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (it->is_directory(ec) && !name.empty() && name[0] == '.') it.disable_recursion_pending();
      else if (it->is_regular_file(ec)) here.push_back(it->path().string());
    }
    std::sort(here.begin(), here.end());
    files.insert(files.end(), here.begin(), here.end());
  }
  return files;
}

nlohmann::json recordJson(const pacs::PacsRecord& r) {
  nlohmann::json j = {{"level", pacs::levelName(r.level)}, {"patient_name", r.patientName}, {"patient_id", r.patientId},
                      {"study_uid", r.studyUid},          {"series_uid", r.seriesUid},     {"study_date", r.studyDate},
                      {"modality", r.modality},           {"description", r.description}};
  if (r.instances >= 0) j["instances"] = r.instances;
  else j["instances"] = nullptr;
  return j;
}

int runFind(pacs::PacsClient& client, const PacsArgs& a) {
  pacs::PacsQuery q;
  const std::string level = value(a, "--level");
  if (!level.empty() && !pacs::parseLevel(level, &q.level)) return fail("--level takes patient, study or series (got '" + level + "')");
  q.patientName = value(a, "--patient-name");
  q.patientId = value(a, "--patient-id");
  q.birthDate = value(a, "--birth-date");
  q.studyDate = value(a, "--study-date");
  q.modality = value(a, "--modality");
  q.accessionNumber = value(a, "--accession");
  q.description = value(a, "--description");
  q.studyUid = value(a, "--study-uid");
  q.seriesUid = value(a, "--series-uid");
  std::vector<pacs::PacsRecord> results;
  std::string error;
  if (!client.find(q, &results, &error)) return fail(error);
  if (a.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& r : results) list.push_back(recordJson(r));
    std::cout << nlohmann::json{{"results", list}}.dump(2) << "\n";
    return 0;
  }
  for (const auto& r : results)
    std::cout << r.patientName << "\t" << r.patientId << "\t" << r.studyDate << "\t" << r.modality << "\t"
              << r.description << "\t" << (r.instances >= 0 ? std::to_string(r.instances) : "?") << "\t"
              << (r.level == pacs::QueryLevel::Series ? r.seriesUid : r.studyUid) << "\n";
  std::cerr << results.size() << " " << pacs::levelName(q.level) << " record(s)\n";
  return 0;
}

int runGet(pacs::PacsClient& client, const PacsArgs& a) {
  pacs::RetrieveRequest request;
  request.studyUid = value(a, "--study-uid");
  request.seriesUid = value(a, "--series-uid");
  request.outFolder = value(a, "--out");
  request.move = a.move;
  if (request.studyUid.empty()) return fail("pacs get needs --study-uid (find it with pacs find)");
  if (request.outFolder.empty()) return fail("pacs get needs --out DIR");
  if (!a.json)
    request.progress = [](int received, int expected) {
      std::cerr << "\r" << received << (expected >= 0 ? " / " + std::to_string(expected) : std::string()) << " file(s)" << std::flush;
    };
  const pacs::RetrieveResult result = client.retrieve(request);
  if (!a.json && result.files + int(result.series.size()) > 0) std::cerr << "\n";
  nlohmann::json series = nlohmann::json::array();
  for (const auto& s : result.series) series.push_back({{"series_uid", s.seriesUid}, {"files", s.files}, {"complete", s.complete}});
  if (a.json) std::cout << nlohmann::json{{"files", result.files}, {"series", series}}.dump(2) << "\n";
  else
    for (const auto& s : result.series)
      std::cout << s.seriesUid << "\t" << s.files << " file(s)\t" << (s.complete ? "complete" : "INCOMPLETE") << "\t" << s.folder << "\n";
  if (!result.ok) return fail(result.error.empty() ? "the retrieval is incomplete" : result.error);
  return 0;
}

bool isSegNrrd(const std::string& p) {
  std::string lower = fs::path(p).filename().string();
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return lower.size() >= 9 && lower.compare(lower.size() - 9, 9, ".seg.nrrd") == 0;
}

// Where the DICOM SEGs written for one store live until they are sent; removed afterwards.
struct TemporaryFolder {
  std::string path;
  bool create(std::string* error) {
    std::error_code ec;
    const fs::path base = fs::temp_directory_path(ec);
    std::random_device random;
    for (int attempt = 0; attempt < 20 && !ec; ++attempt) {
      const fs::path p = base / ("fivrs-seg-" + std::to_string(random()));
      if (fs::create_directory(p, ec)) {
        path = p.string();
        return true;
      }
    }
    *error = "cannot make a temporary folder for the DICOM SEG" + (ec ? ": " + ec.message() : std::string());
    return false;
  }
  ~TemporaryFolder() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

int runStore(pacs::PacsClient& client, const PacsArgs& a) {
  if (a.paths.empty()) return fail("pacs store needs DICOM files or folders to send");
  std::vector<std::string> dicomPaths, segmentations;
  for (const std::string& p : a.paths) (isSegNrrd(p) ? segmentations : dicomPaths).push_back(p);
  std::string error;
  std::vector<std::string> files = filesUnder(dicomPaths, &error);
  if (!error.empty()) return fail(error);
  TemporaryFolder temp;
  if (!segmentations.empty()) {
    const std::string reference = value(a, "--reference");
    if (reference.empty())
      return fail("'" + segmentations.front() + "': sending a segmentation needs --reference DICOM, the series it was made on");
    if (!temp.create(&error)) return fail(error);
    for (std::size_t i = 0; i < segmentations.size(); ++i) {
      const std::string out = temp.path + "/seg" + std::to_string(i + 1) + ".dcm";
      if (!fivrs::exportDicomSeg(segmentations[i], reference, out, &error)) return fail(error);
      files.push_back(out);
    }
  }
  pacs::StoreResult result;
  if (!client.store(files, &result, &error)) return fail(error);
  if (a.json) std::cout << nlohmann::json{{"sent", result.sent}, {"failed", result.failed}, {"problems", result.problems}}.dump(2) << "\n";
  else std::cout << result.sent << " file(s) sent, " << result.failed << " not\n";
  for (const std::string& p : result.problems) std::cerr << "warning: " << p << "\n";
  return result.failed == 0 ? 0 : fail(std::to_string(result.failed) + " file(s) were not stored");
}

}  // namespace

int runPacs(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << "usage: fivrs-cli\n" << kPacsUsage;
    return 0;
  }
  PacsArgs a;
  std::string error;
  if (!parse(args, &a, &error)) return fail(error);
  pacs::PacsServer server;
  const std::string serverText = value(a, "--server");
  if (serverText.empty()) return fail("pacs " + a.action + " needs --server AET@HOST:PORT");
  if (!pacs::parsePacsServer(serverText, &server, &error)) return fail(error);
  pacs::LocalAe local;
  if (!value(a, "--aet").empty()) local.aeTitle = value(a, "--aet");
  if (const std::string why = pacs::aeTitleProblem(local.aeTitle); !why.empty()) return fail("--aet: " + why);
  int n = 0;
  if (!value(a, "--port").empty()) {
    if (!number(value(a, "--port"), 1, 65535, &n)) return fail("--port takes a port number 1-65535");
    local.storagePort = static_cast<uint16_t>(n);
  }
  if (!value(a, "--timeout").empty()) {
    if (!number(value(a, "--timeout"), 1, 3600, &n)) return fail("--timeout takes whole seconds, 1-3600");
    local.timeoutSeconds = n;
  }
  pacs::PacsClient client(server, local);
  if (a.action == "echo") {
    if (!client.echo(&error)) return fail(error);
    if (a.json) std::cout << nlohmann::json{{"ok", true}, {"server", server.text()}}.dump() << "\n";
    else std::cout << server.text() << " answers C-ECHO\n";
    return 0;
  }
  if (a.action == "find") return runFind(client, a);
  if (a.action == "get") return runGet(client, a);
  return runStore(client, a);
}
