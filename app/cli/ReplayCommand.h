#pragma once
// fivrs-cli replay REC --out FILE.seg.nrrd [--anatomy PATH] [--until SECONDS]: applies every
// voxel-removal event of a recording to its anatomy and writes the drilled result (INTERFACES.md).
#include <string>
#include <vector>

int runReplay(const std::vector<std::string>& args);
extern const char* const kReplayUsage;
