#include "ReplayCommand.h"

#include <cmath>
#include <iostream>
#include <limits>

#include "CliFail.h"
#include "io/DatasetWriter.h"
#include "io/replay/ReplayCarving.h"
#include "io/recording/SessionReader.h"

const char* const kReplayUsage =
    "  replay REC --out FILE.seg.nrrd [--anatomy PATH] [--until SECONDS]\n"
    "                                      the recording's removals applied to its anatomy\n";

using fivrs::cli::fail;

int runReplay(const std::vector<std::string>& args) {
  std::string rec, out, anatomy;
  double until = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--out" || a == "--anatomy" || a == "--until") {
      if (i + 1 >= args.size()) return fail(a + " needs a value");
      const std::string v = args[++i];
      if (a == "--out") out = v;
      else if (a == "--anatomy") anatomy = v;
      else {
        try { until = std::stod(v); } catch (const std::exception&) { until = -1; }
        if (!(until >= 0)) return fail("--until takes a time in seconds >= 0 (got '" + v + "')");
      }
    } else if (!a.empty() && a[0] == '-') {
      return fail("unknown option '" + a + "' for replay; see fivrs-cli --help");
    } else if (rec.empty()) {
      rec = a;
    } else {
      return fail("replay takes one REC (got '" + rec + "' and '" + a + "')");
    }
  }
  if (rec.empty()) return fail("replay needs REC, a recording folder or file");
  if (out.empty()) return fail("replay needs --out FILE.seg.nrrd");
  const fivrs::recording::Recording recording = fivrs::recording::readRecording(rec);
  for (const std::string& w : recording.warnings) std::cerr << "warning: " << w << "\n";
  const auto source = fivrs::recording::loadRecordedAnatomy(recording, anatomy);
  const auto drilled = fivrs::drilledAnatomy(*source, fivrs::recording::removedMaskAt(recording, source->geometry(), until));
  drilled->occupancy.reset();
  std::string error;
  if (!fivrs::writeDataset(*drilled, out, &error)) return fail(error);
  return 0;
}
