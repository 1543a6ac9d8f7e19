#pragma once
// fivrs-cli report REC [--reference DIR] [--anatomy PATH] --out FILE.pdf: the session report
// (app/report/SessionReport.h; INTERFACES.md).
#include <string>
#include <vector>

int runReport(const std::vector<std::string>& args);
extern const char* const kReportUsage;
