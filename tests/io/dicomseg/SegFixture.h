#pragma once
// A segmentation made in code on a real scan's grid, for the DICOM SEG tests: "bright" (upper
// half of the intensity range) and "band" (a lower band from slice 5 on) share layer 0; "box"
// (80x80x8 voxels) overlaps "bright" and lies on layer 1.
#include <cstdint>
#include <string>
#include <vector>

#include "core/Dataset.h"

namespace fivrs::segtest {

Segmentation makeTestSegmentation(const Dataset& scan);
// Voxels of segment `s` as a 0/1 mask over its grid.
std::vector<std::uint8_t> maskOf(const Segmentation& seg, const Segment& s);
const Segment* byName(const Segmentation& s, const std::string& name);

}  // namespace fivrs::segtest
