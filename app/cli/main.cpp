// fivrs-cli: the headless front on the same libraries as the workstation (INTERFACES.md).
// Every failure is one "error: ..." line on stderr and exit code 2.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "CliFail.h"
#include "io/DataSource.h"
#include "io/DatasetWriter.h"
#include "io/InfoJson.h"
#include "DrillCommand.h"
#include "EditCommand.h"
#include "MetricsCommand.h"
#include "PacsCommand.h"
#include "ReplayCommand.h"
#include "RenderCommand.h"

namespace {

constexpr const char* kUsage =
    "usage: fivrs-cli COMMAND ...\n"
    "  info PATH [--series UID] [--json]   describe the volumes and segments of PATH\n"
    "  convert IN OUT [--series UID]       write IN as OUT (.nrrd, .seg.nrrd, .nii.gz, .yaml)\n"
    "  render PATH --out FILE.png [...]    render like the 3D view (fivrs-cli render --help)\n"
    "  drill PATH --scenario S.json --out DIR [--realtime] [--save-result F.seg.nrrd] [--json]\n"
    "                                      run a scripted drilling session and record it\n"
    "  replay REC --out F.seg.nrrd [--anatomy PATH] [--until S]\n"
    "                                      apply a recording's removals to its anatomy\n"
    "  metrics REC [--json | --csv]        skill metrics of a recording\n"
    "  edit IN --op OP [--op OP ...] --out OUT.seg.nrrd [--segment NAME] [--segmentation S]  segment editor effects\n"
    "  pacs echo|find|get|store --server AET@HOST:PORT ...\n"
    "                                      query and retrieve from a PACS (fivrs-cli pacs --help)\n"
    "PATH: a DICOM file or folder, .nrrd/.nhdr, .seg.nrrd, .nii/.nii.gz, an ADF .yaml,\n"
    "      or demo:temporal-bone[?spacing=MM]\n";

using fivrs::cli::fail;

// Splits ARGS into positional paths and the --series option; false with *error on anything else.
bool parsePathsAndSeries(const std::vector<std::string>& args, const std::string& command,
                         std::vector<std::string>* paths, fivrs::LoadOptions* options, std::string* error) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--series") {
      if (i + 1 >= args.size()) { *error = "--series needs a series instance UID"; return false; }
      options->seriesUid = args[++i];
    } else if (!args[i].empty() && args[i][0] == '-' && args[i] != "-") {
      *error = "unknown option '" + args[i] + "' for " + command + "; see fivrs-cli --help";
      return false;
    } else {
      paths->push_back(args[i]);
    }
  }
  return true;
}

int runInfo(std::vector<std::string> args) {
  const auto jsonFlag = std::find(args.begin(), args.end(), "--json");
  const bool json = jsonFlag != args.end();
  if (json) args.erase(jsonFlag);
  std::vector<std::string> paths;
  fivrs::LoadOptions options;
  std::string error;
  if (!parsePathsAndSeries(args, "info", &paths, &options, &error)) return fail(error);
  if (paths.size() != 1) return fail("info takes one PATH; see fivrs-cli --help");
  const fivrs::LoadResult result = fivrs::loadDataSource(paths[0], options);
  if (!result.ok()) return fail(result.error.empty() ? "no volume could be loaded from '" + paths[0] + "'" : result.error);
  std::cout << (json ? fivrs::infoJson(result) + "\n" : fivrs::infoText(result));
  return 0;
}

int runConvert(const std::vector<std::string>& args) {
  std::vector<std::string> paths;
  fivrs::LoadOptions options;
  std::string error;
  if (!parsePathsAndSeries(args, "convert", &paths, &options, &error)) return fail(error);
  if (paths.size() != 2) return fail("convert needs IN and OUT; see fivrs-cli --help");
  const fivrs::LoadResult result = fivrs::loadDataSource(paths[0], options);
  if (!result.ok()) return fail(result.error.empty() ? "no volume could be loaded from '" + paths[0] + "'" : result.error);
  if (result.datasets.size() > 1) {
    std::string ids;
    for (const auto& d : result.datasets) ids += (ids.empty() ? "" : ", ") + d->id;
    return fail("'" + paths[0] + "' holds " + std::to_string(result.datasets.size()) + " volumes; pick one with --series (" + ids + ")");
  }
  if (!fivrs::writeDataset(*result.datasets.front(), paths[1], &error)) return fail(error);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return fail("no command given; see fivrs-cli --help");
  const std::string command = args.front();
  args.erase(args.begin());
  try {
    if (command == "--help" || command == "-h" || command == "help") {
      std::cout << kUsage;
      return 0;
    }
    if (command == "info") return runInfo(args);
    if (command == "convert") return runConvert(args);
    if (command == "render") return runRender(args);
    if (command == "drill") return runDrill(args);
    if (command == "replay") return runReplay(args);
    if (command == "metrics") return runMetrics(args);
    if (command == "edit") return runEdit(args);
    if (command == "pacs") return runPacs(args);
    return fail("unknown command '" + command + "'; see fivrs-cli --help");
  } catch (const std::bad_alloc&) {
    return fail("out of memory while running '" + command + "'; close other programs or use a smaller data set");
  } catch (const std::exception& e) {
    return fail(std::string("'") + command + "' failed: " + e.what());
  }
}
