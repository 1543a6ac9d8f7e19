#pragma once
// Pure parsers for the HID input reports of the devices devices/ knows, so they are tested with
// byte arrays and never need the hardware. hidapi hands numbered reports over with the report
// ID as the first byte.
#include <array>
#include <cstddef>
#include <cstdint>

#include "core/ImageGeometry.h"

namespace fivrs::devices {

// ---- 3Dconnexion SpaceMouse ------------------------------------------------------------------
// Report 1: translation x, y, z (int16 LE); newer models (SpaceMouse Wireless/Pro Wireless/
// Enterprise) send 13-byte report 1 with rotation rx, ry, rz after it. Report 2: rotation.
// Report 3: buttons, a little-endian bit mask. Device axes: x right, y towards the user, z down.
struct SpaceMouseRaw {
  std::array<int, 6> axes{};  // x, y, z, rx, ry, rz (raw, about -350..350)
  uint32_t buttons = 0;
};

enum SpaceMouseReportContent : int { kSpaceMouseNone = 0, kSpaceMouseTranslation = 1, kSpaceMouseRotation = 2, kSpaceMouseButtons = 4 };

// Updates `raw` from one report and says what it contained (0 for unknown or short reports).
int parseSpaceMouseReport(const uint8_t* data, std::size_t size, SpaceMouseRaw& raw);

struct SpaceMouseScaling {
  double fullScale = 350.0;           // raw value of a full deflection
  double deadZone = 0.06;             // fraction of full scale that reads 0 (the cap never rests at 0)
  double maxTranslationMmPerS = 20.0;
  double maxRotationRadPerS = 0.8;
  std::array<int, 6> sign{1, 1, 1, 1, 1, 1};  // per axis, after the frame change
};

// Raw axes -> velocities in the motion frame (x right, y up, z towards the viewer): device y
// (towards the user) becomes +z, device z (down) becomes -y; rotations follow the same proper
// rotation of axes. The dead zone is removed continuously (the output starts at 0 at its edge).
void spaceMouseToMotion(const SpaceMouseRaw& raw, const SpaceMouseScaling& scaling, Vec3& translationMmPerS,
                        Vec3& rotationRadPerS);

// ---- Foot pedals -----------------------------------------------------------------------------
enum class PedalReportFormat {
  // PCsensor / iKKEGOL style pedals that act as a USB keyboard: 8-byte boot report
  // (modifiers, reserved, six key codes), 9 bytes with a report ID first; any key or modifier
  // down reads as pedal 0 pressed. Other report sizes: any non-zero byte.
  KeyboardSwitch,
  // VEC Infinity IN-USB-1/2: a 16-bit LE bit mask, 1 left, 2 middle, 4 right.
  InfinityBitmask,
};

// Bit i set: pedal i is down.
uint32_t parsePedalReport(PedalReportFormat format, const uint8_t* data, std::size_t size);

}  // namespace fivrs::devices
