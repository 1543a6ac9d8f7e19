#include "DataCommands.h"

#include <algorithm>
#include <iostream>

#include "CliFail.h"
#include "io/DataSource.h"
#include "io/DatasetWriter.h"
#include "io/InfoJson.h"

using fivrs::cli::fail;

namespace {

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

}  // namespace

int runInfo(const std::vector<std::string>& words) {
  std::vector<std::string> args = words;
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
