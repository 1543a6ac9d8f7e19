#pragma once
// fivrs-cli study DIR --out FILE.csv [--participants FILE.csv]: one row per recorded session
// under DIR with every metric of `metrics --json` as its own column (INTERFACES.md, StudyTable.h).
#include <string>
#include <vector>

int runStudy(const std::vector<std::string>& args);
extern const char* const kStudyUsage;
