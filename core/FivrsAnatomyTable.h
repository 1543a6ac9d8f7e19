#pragma once
// The FIVRS anatomy colour table: the names and RGBA colours the FIVRS drilling simulator's
// temporal bones are painted with (the JHU/LCSR anatomy table; ear3_171's labels.json lists the
// same), each with the tissue it is. PNG stacks keep segment identity only as colour, so a FIVRS
// anatomy shipped without a labels.json gets its names from here.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "Segment.h"

namespace fivrs {

struct FivrsAnatomyEntry {
  const char* name;
  std::array<uint8_t, 4> rgba;  // alpha 0: the background ("Empty/air"), never a segment
  TissueMaterial material;
};

// In the table's own order ("Empty/air" first, then Bone, ...), which gives FIVRS label values:
// an entry's label is its rank among the opaque entries (Bone = 1).
const std::vector<FivrsAnatomyEntry>& fivrsAnatomyTable();

// The entry of this name (case-insensitive; '_' and ' ' alike), or nullptr.
const FivrsAnatomyEntry* findFivrsAnatomyByName(const std::string& name);

}  // namespace fivrs
