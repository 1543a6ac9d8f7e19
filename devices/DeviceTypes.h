#pragma once
// The vocabulary every input device and the mixer share: what a device is, whether it is there,
// and what it contributes. Levels (held keys, pedal depth, velocities) live in InputState and are
// sampled each tick; one-shot requests (a button press) are DeviceActions, so a press is never
// lost between two ticks and never repeats.
#include <cstdint>

#include "sim/streams/Pose.h"

namespace fivrs::devices {

using sim::Pose;
using sim::Quat;

enum class DeviceKind { Keyboard, SpaceMouse, FootPedal, HapticDevice };
enum class ConnectionState { Connected, Disconnected, Error };

// Where a device's 6D velocity goes: the drill's goal pose or the 3D view's camera.
enum class MotionTarget { Drill, Camera };

// One-shot requests from buttons and keys.
enum class DeviceAction { DrillToggle, BurrNext, BurrPrevious, BurrTypeToggle, IrrigationToggle };

// What a device can contribute (fixed for the device's lifetime, so the mixer knows a pedal is a
// pedal even while it is unplugged).
enum Capability : uint32_t {
  kMotion = 1u << 0,        // 6D velocity (keyboard, SpaceMouse)
  kAbsolutePose = 1u << 1,  // absolute pose in the device's workspace (haptic device)
  kPedal = 1u << 2,         // drill pedal 0..1
  kClutch = 1u << 3,        // a clutch button
};

struct InputState {
  // 6D velocity in the motion frame (x right, y up, z towards the viewer once the app gives the
  // mixer the camera's frame; LPS axes until then).
  MotionTarget motionTarget = MotionTarget::Drill;
  Vec3 translationMmPerS{0, 0, 0};
  Vec3 rotationRadPerS{0, 0, 0};
  Pose pose;           // absolute pose, device workspace mm (haptic devices)
  double pedal = 0.0;  // 0..1; switch-only pedals report 0 or 1
  bool clutch = false;
  // A camera button is held (a haptic stylus' button 2): the device's motion moves the view like a
  // microscope instead of the drill, which holds meanwhile as with the clutch.
  bool camera = false;
};

const char* deviceKindName(DeviceKind kind);
const char* connectionStateName(ConnectionState state);
const char* deviceActionName(DeviceAction action);

}  // namespace fivrs::devices
