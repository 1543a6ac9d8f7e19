#include "CriticalDistanceRamp.h"

#include <algorithm>
#include <cstdio>

namespace fivrs {

RampColour criticalDistanceColour(double d, double margin) {
  const RampColour red{0.95, 0.15, 0.1}, amber{1.0, 0.7, 0.1}, green{0.2, 0.8, 0.3};
  const double amberAt = margin + 2.0, greenAt = margin + 5.0;
  auto mix = [](const RampColour& a, const RampColour& b, double t) {
    t = std::clamp(t, 0.0, 1.0);
    return RampColour{a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
  };
  if (d <= margin) return red;
  if (d <= amberAt) return mix(red, amber, (d - margin) / (amberAt - margin));
  return mix(amber, green, (d - amberAt) / (greenAt - amberAt));
}

std::string criticalDistanceText(const std::string& structure, double d) {
  char text[64];
  if (d <= 0) std::snprintf(text, sizeof text, " inside");
  else std::snprintf(text, sizeof text, " %.1f mm", d);
  return structure + text;
}

}  // namespace fivrs
