#pragma once
// What the input devices tell the simulation each tick: the device (goal) pose, the pedal and
// the drill switch. devices/ produces it, the simulation thread reads the newest one per tick.
#include <cstdint>

#include "Pose.h"

namespace fivrs::sim {

struct DrillInput {
  Pose goal;                // device pose mapped into the anatomy, LPS mm
  double speed = 0.0;       // pedal value 0..1 (1 when a switch-only device says "on")
  bool drillOn = false;     // pedal pressed, or the keyboard toggle when no pedal is attached
  bool clutch = false;      // the device moves without moving the goal (goal is held)
  bool irrigation = false;  // saline flows at the burr (cools it: ThermalModel.h)
  // False when the device that commands the drill (pedal, haptic device) has gone away: the
  // simulation stops the drill in that tick and reports DeviceDisconnected once.
  bool commandDeviceConnected = true;
};

}  // namespace fivrs::sim
