#pragma once
// How the live distance to the nearest critical structure is shown (HUD, Drill and Session
// docks): one colour ramp everywhere, so a trainee and the attending read the same signal.
// Red at or inside the warning margin (1 mm by default), through amber, to green from 6 mm on.
#include <string>

namespace fivrs {

struct RampColour {
  double r = 0, g = 0, b = 0;  // 0..1
};

RampColour criticalDistanceColour(double distanceMm, double marginMm = 1.0);

// "Facial_Nerve 3.2 mm" (one decimal; "inside" for a distance at or below zero).
std::string criticalDistanceText(const std::string& structure, double distanceMm);

}  // namespace fivrs
