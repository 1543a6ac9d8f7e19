#pragma once
// fivrs-cli autoseg TARGET --atlas PATH [--atlas PATH ...] [--side left|right] --out OUT.seg.nrrd
// [--json]: multi-atlas segmentation (autoseg/AutoSegmenter.h), INTERFACES.md.
#include <string>
#include <vector>

extern const char* const kAutosegUsage;

int runAutoseg(const std::vector<std::string>& args);
