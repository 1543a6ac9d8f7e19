#pragma once
// Opens what a user names (a file, a folder, a demo URI) with the reader its format needs. The
// workstation, fivrs-cli and fivrs-bench all load through here, so a format exists once.
#include <string>

#include "io/common/LoadResult.h"

namespace fivrs {

LoadResult loadDataSource(const std::string& path, const LoadOptions& options = {});

}  // namespace fivrs
