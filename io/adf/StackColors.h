#pragma once
// From the colours found in a FIVRS/AMBF PNG stack to segments: which colour is which table
// entry (exactly, as a PNG artefact of it, or within a few levels), and what the colours no
// entry explains become.
//
// The table is the stack's labels.json, or the built-in FIVRS anatomy colour table when there is
// none. When the explained colours hold at least half of the stack's painted voxels, the stack is
// painted with that table: a colour left unexplained (LT143 has three, 56 voxels) is listed in an
// "unknown-colors" warning and its voxels become background (0), not a segment. Background rather
// than the nearest structure: the nearest colour of an unexplained one can be a nerve's, and a
// few voxels of air are a smaller error than a nerve grown by voxels of unknown origin. A stack
// the table does not explain (painted by another tool) keeps one segment per colour, named by its
// hex code, as before.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ColorTable.h"
#include "core/Dataset.h"

namespace fivrs {

struct StackColor {
  std::array<uint8_t, 4> rgba;
  std::size_t voxels = 0;
};

struct ResolvedStackColors {
  std::vector<Segment> segments;  // by label value
  std::vector<uint8_t> labelOf;   // per StackColor: its label value, 0 for background
  std::vector<Warning> warnings;
};

// `colors` are the distinct colours with alpha > 0. `table` may be null (no labels.json): the
// built-in FIVRS table is used. `tableName` says where the table came from, for the warnings.
// Throws std::runtime_error when more than 255 labels would be needed.
ResolvedStackColors resolveStackColors(const std::vector<StackColor>& colors, const ColorTable* table,
                                       const std::string& tableName);

}  // namespace fivrs
