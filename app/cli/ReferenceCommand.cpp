#include "ReferenceCommand.h"

#include <iostream>

#include "CliFail.h"
#include "io/replay/ExpertReference.h"

const char* const kReferenceUsage =
    "  reference REC [REC...] --out EXPERT.nrrd\n"
    "                                      per voxel, the fraction of the (expert) recordings that removed it\n";

using fivrs::cli::fail;

int runReference(const std::vector<std::string>& args) {
  std::vector<std::string> recordings;
  std::string out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--out") {
      if (i + 1 >= args.size()) return fail("--out needs a value; see fivrs-cli --help");
      out = args[++i];
    } else if (!a.empty() && a[0] == '-') {
      return fail("unknown option '" + a + "' for reference; see fivrs-cli --help");
    } else {
      recordings.push_back(a);
    }
  }
  if (recordings.empty()) return fail("reference needs one or more REC, recording folders or files of one anatomy");
  if (out.empty()) return fail("reference needs --out EXPERT.nrrd");
  if (const std::string problem = fivrs::recording::expertReferencePathProblem(out); !problem.empty()) return fail(problem);
  std::vector<std::string> warnings;
  std::shared_ptr<fivrs::Volume> reference;
  try {
    reference = fivrs::recording::buildExpertReference(recordings, &warnings);
  } catch (const std::runtime_error& e) {
    // Already "<file>: what is wrong; what to do".
    for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
    return fail(e.what());
  }
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
  std::string error;
  if (!fivrs::recording::saveExpertReference(reference, out, &error)) return fail(error);
  std::cout << out << "\n";
  return 0;
}
