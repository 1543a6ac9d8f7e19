#pragma once
// fivrs-cli info PATH [--series UID] [--json] and fivrs-cli convert IN OUT [--series UID]
// (INTERFACES.md): load a data source and describe it or write it in another format. Light
// commands: they need the readers and writers (io/) only, no VTK, no engine, no HDF5.
#include <string>
#include <vector>

// ARGS are the words after the command. Return 0, or 2 with one "error: ..." line on stderr.
int runInfo(const std::vector<std::string>& args);
int runConvert(const std::vector<std::string>& args);
