// fivrs-cli: the headless front on the same libraries as the workstation (INTERFACES.md).
// Every failure is one "error: ..." line on stderr and exit code 2.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "io/DataSource.h"
#include "io/InfoJson.h"

namespace {

constexpr const char* kUsage =
    "usage: fivrs-cli COMMAND ...\n"
    "  info PATH [--series UID] [--json]   describe the volumes and segments of PATH\n"
    "PATH: a DICOM file or folder, .nrrd/.nhdr, .seg.nrrd, .nii/.nii.gz, an ADF .yaml,\n"
    "      or demo:temporal-bone[?spacing=MM]\n";

int fail(const std::string& message) {
  std::cerr << "error: " << message << "\n";
  return 2;
}

int runInfo(const std::vector<std::string>& args) {
  std::string path;
  fivrs::LoadOptions options;
  bool json = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--json") json = true;
    else if (args[i] == "--series") {
      if (i + 1 >= args.size()) return fail("--series needs a series instance UID");
      options.seriesUid = args[++i];
    } else if (!args[i].empty() && args[i][0] == '-') {
      return fail("unknown option '" + args[i] + "' for info; see fivrs-cli --help");
    } else if (path.empty()) {
      path = args[i];
    } else {
      return fail("info takes one PATH, got '" + path + "' and '" + args[i] + "'");
    }
  }
  if (path.empty()) return fail("info needs a PATH; see fivrs-cli --help");
  const fivrs::LoadResult result = fivrs::loadDataSource(path, options);
  if (!result.ok()) return fail(result.error.empty() ? "no volume could be loaded from '" + path + "'" : result.error);
  std::cout << (json ? fivrs::infoJson(result) + "\n" : fivrs::infoText(result));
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
    return fail("unknown command '" + command + "'; see fivrs-cli --help");
  } catch (const std::bad_alloc&) {
    return fail("out of memory while running '" + command + "'; close other programs or use a smaller data set");
  } catch (const std::exception& e) {
    return fail(std::string("'") + command + "' failed: " + e.what());
  }
}
