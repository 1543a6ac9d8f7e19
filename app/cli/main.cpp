// fivrs-cli: the headless front on the same libraries as the workstation (INTERFACES.md).
// Every failure is one "error: ..." line on stderr and exit code 2.
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "AutosegCommand.h"
#include "BatchCommand.h"
#include "CliFail.h"
#include "DataCommands.h"
#include "EditCommand.h"
#include "HeavyCommands.h"
#include "PacsCommand.h"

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
    "  metrics REC [--json | --csv] [--reference EXPERT.nrrd]\n"
    "                                      skill metrics of a recording (and its final product)\n"
    "  reference REC [REC...] --out EXPERT.nrrd\n"
    "                                      per voxel, the fraction of the recordings that removed it\n"
    "  study DIR --out FILE.csv [--participants P.csv]\n"
    "                                      one row per recorded session under DIR, every metric a column\n"
    "  batch JOBS.json [--executor local|slurm] [--workers N] [--partition P] [--resume]\n"
    "                                      run a list of fivrs-cli jobs locally or on Slurm\n"
    "  report REC [--reference DIR] --out FILE.pdf\n"
    "                                      a PDF report of the session (metrics, plots, removed volume)\n"
    "  edit IN --op OP [--op OP ...] --out OUT.seg.nrrd [--segment NAME] [--segmentation S]  segment editor effects\n"
    "  autoseg TARGET --atlas PATH [--atlas PATH ...] [--side left|right] --out OUT.seg.nrrd [--json]\n"
    "                                      multi-atlas segmentation of a CT\n"
    "  pacs echo|find|get|store --server AET@HOST:PORT ...\n"
    "                                      query and retrieve from a PACS (fivrs-cli pacs --help)\n"
    "PATH: a DICOM file or folder, .nrrd/.nhdr, .seg.nrrd, .nii/.nii.gz, an ADF .yaml,\n"
    "      or demo:temporal-bone[?spacing=MM]\n";

using fivrs::cli::fail;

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
    // render, drill, replay, metrics: loaded on demand (HeavyCommands.h)
    if (fivrs::cli::isHeavyCommand(command)) return fivrs::cli::runHeavyCommand(command, args);
    if (command == "edit") return runEdit(args);
    if (command == "pacs") return runPacs(args);
    if (command == "batch") return runBatch(args);
    if (command == "autoseg") return runAutoseg(args);
    return fail("unknown command '" + command + "'; see fivrs-cli --help");
  } catch (const std::bad_alloc&) {
    return fail("out of memory while running '" + command + "'; close other programs or use a smaller data set");
  } catch (const std::exception& e) {
    return fail(std::string("'") + command + "' failed: " + e.what());
  }
}
