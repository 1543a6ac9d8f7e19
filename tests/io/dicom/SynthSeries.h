#pragma once
// Helpers shared by the synthetic-series tests: write a stack of single-frame files and check
// which source position a loaded slice came from.
#include <array>
#include <string>
#include <vector>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcxfer.h>

#include "DicomTestWriter.h"
#include "core/Dataset.h"
#include "io/common/LoadResult.h"

namespace fivrs::test {

// Writes one single-frame file per position; pixel (i, j) of the slice at positions[k] holds
// i + 10 j + 100 k, so the voxels show which position a slice came from. False (with a QtTest
// failure recorded) when a file cannot be written.
bool writeSeries(const std::string& dir, SynthImage img, const std::vector<std::array<double, 3>>& positions,
                 int xfer = EXS_LittleEndianExplicit, const std::string& prefix = "img");

// n axial positions `step` mm apart from z0.
std::vector<std::array<double, 3>> axialStack(int n, double step, double z0 = 0);

// Whether slice k of d holds the pattern of source position `source`.
bool sliceHolds(const Dataset& d, int k, int source);

// The rejected entry whose reason or id contains `needle`, or null.
const RejectedInput* findRejected(const LoadResult& r, const std::string& needle);

}  // namespace fivrs::test
