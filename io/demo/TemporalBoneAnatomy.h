#pragma once
// The anatomy of the temporal-bone phantom (internal to io/): its labels, the CT numbers of its
// materials and the list of paint operations that DemoTemporalBone.cpp rasterizes. Patient LPS
// millimetres, a right ear: lateral is -x, anterior -y, superior +z.
#include <cstdint>
#include <vector>

#include "DemoGeometry.h"

namespace fivrs::demo {

// Labels (the segment table in DemoTemporalBone.cpp names them).
enum Label : uint8_t {
  kEmpty = 0, kBone, kSigmoid, kDura, kEac, kTmj, kIca, kIac, kCanals, kVestibule, kCochlea,
  kFacial, kChorda, kMalleus, kIncus, kStapes
};

// CT numbers (HU) of the materials.
inline constexpr double kAir = -1000, kSoft = 40, kBlood = 50, kDuraHu = 55, kNerve = 30,
                        kFluid = 15, kCanalWall = 1400, kOticCapsule = 2000, kOssicle = 1500,
                        kJoint = 80;

inline constexpr double kSkinX = -17.5;  // lateral skin surface; air beyond (the EAC opens there)

// The anatomy, in paint order: later operations overwrite earlier ones.
std::vector<Op> buildAnatomy();

}  // namespace fivrs::demo
