#pragma once
// The burrs a trainee can mount: 1, 2, 4 or 6 mm, cutting (fluted, fast) or diamond (coated,
// slow and controlled, used near critical structures).
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace fivrs::sim {

enum class BurrType { Cutting, Diamond };

struct Burr {
  double diameterMm = 4.0;
  BurrType type = BurrType::Cutting;
  double radiusMm() const { return 0.5 * diameterMm; }
  bool operator==(const Burr& o) const { return diameterMm == o.diameterMm && type == o.type; }
  bool operator!=(const Burr& o) const { return !(*this == o); }
};

// The sizes of a standard otology burr set.
inline constexpr std::array<double, 4> kBurrDiametersMm{1.0, 2.0, 4.0, 6.0};

// "cutting" / "diamond" (INTERFACES.md scenario and recording spelling).
const char* burrTypeName(BurrType type);
std::optional<BurrType> parseBurrType(std::string_view name);
// "4 mm cutting"
std::string burrLabel(const Burr& burr);

// Bone removed per second (mm^3/s) at full speed and at or above the reference contact force.
// A burr's cutting edge length grows with its diameter, and the depth of cut it can take does
// too, so the rate scales with d^2; diamond grit abrades at about a third of a fluted burr's rate.
double nominalRemovalRateMm3PerS(const Burr& burr);

}  // namespace fivrs::sim
