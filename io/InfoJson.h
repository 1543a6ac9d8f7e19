#pragma once
// The `fivrs-cli info --json` report of INTERFACES.md, built from a LoadResult.
#include <string>

#include "DataSource.h"

namespace fivrs {

// Pretty-printed JSON object (one per call), without a trailing newline.
std::string infoJson(const LoadResult& result);

// One human-readable paragraph per volume, for `fivrs-cli info` without --json.
std::string infoText(const LoadResult& result);

}  // namespace fivrs
