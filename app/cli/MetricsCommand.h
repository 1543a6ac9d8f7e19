#pragma once
// fivrs-cli metrics REC [--json] [--csv]: the session's skill metrics (INTERFACES.md).
#include <string>
#include <vector>

int runMetrics(const std::vector<std::string>& args);
extern const char* const kMetricsUsage;
