#include "Burr.h"

#include <cstdio>

namespace fivrs::sim {

const char* burrTypeName(BurrType type) { return type == BurrType::Diamond ? "diamond" : "cutting"; }

std::optional<BurrType> parseBurrType(std::string_view name) {
  if (name == "cutting") return BurrType::Cutting;
  if (name == "diamond") return BurrType::Diamond;
  return std::nullopt;
}

std::string burrLabel(const Burr& burr) {
  char text[48];
  std::snprintf(text, sizeof text, "%g mm %s", burr.diameterMm, burrTypeName(burr.type));
  return text;
}

double nominalRemovalRateMm3PerS(const Burr& burr) {
  // 4 mm cutting burr: 40 mm^3/s of cortical bone at full speed, within the 10..100 mm^3/s that
  // high-speed otologic drills are reported to reach; d^2 scaling between sizes.
  const double perMm2 = burr.type == BurrType::Diamond ? 0.85 : 2.5;
  return perMm2 * burr.diameterMm * burr.diameterMm;
}

}  // namespace fivrs::sim
