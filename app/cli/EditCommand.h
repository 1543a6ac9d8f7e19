#pragma once
// fivrs-cli edit IN --op OP [--op OP ...] --out OUT.seg.nrrd [--segment NAME] [--segmentation S.seg.nrrd]:
// the segment editor's effects applied in order to one segment and saved as 3D Slicer writes a
// .seg.nrrd (INTERFACES.md). The effects are editor/'s, the same the editor panel runs.
#include <string>
#include <vector>

int runEdit(const std::vector<std::string>& args);
extern const char* const kEditUsage;
