#pragma once
// A scripted drilling session (INTERFACES.md SCENARIO.json): device poses and commands at
// waypoints. Positions and the pedal are interpolated linearly; drill_on, burr_mm and burr_type
// hold from one waypoint to the next.
#include <string>
#include <vector>

#include "sim/streams/Burr.h"
#include "sim/streams/DrillInput.h"

namespace fivrs::sim {

struct Waypoint {
  double t = 0.0;
  Vec3 tip{0, 0, 0};   // burr centre, LPS mm
  Vec3 axis{0, 0, 1};  // tip towards the handle
  bool drillOn = false;
  Burr burr;
  double speed = 0.0;
  bool irrigation = false;  // from this waypoint on, like drill_on
};

struct Scenario {
  double rateHz = 1000.0;
  std::vector<Waypoint> waypoints;

  double duration() const { return waypoints.empty() ? 0.0 : waypoints.back().t; }
  // The device input and the mounted burr at time t (clamped to the script's span).
  DrillInput inputAt(double t, Burr* burr) const;
};

// Throws std::runtime_error naming what is wrong (which waypoint, which field).
Scenario parseScenario(const std::string& json);
Scenario loadScenario(const std::string& path);

}  // namespace fivrs::sim
