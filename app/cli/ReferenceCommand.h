#pragma once
// fivrs-cli reference REC [REC...] --out EXPERT.nrrd: for each voxel of the recordings' anatomy,
// the fraction of them that removed it (INTERFACES.md), for `metrics --reference`.
#include <string>
#include <vector>

int runReference(const std::vector<std::string>& args);
extern const char* const kReferenceUsage;
