#pragma once
// fivrs-cli pacs echo|find|get|store --server AET@HOST:PORT [--aet OURS] [--port OURPORT] ...
// (INTERFACES.md): the workstation's PACS client from the command line, for scripts and tests.
#include <string>
#include <vector>

int runPacs(const std::vector<std::string>& args);
extern const char* const kPacsUsage;
