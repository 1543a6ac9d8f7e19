#pragma once
// The USB HID devices devices/ recognises, by vendor and product ID. Sources: the device tables
// of pyspacemouse (3Dconnexion models), rgerganov/footswitch (PCsensor/iKKEGOL pedals) and VEC's
// Infinity pedal as several open drivers use it.
#include <cstdint>
#include <optional>

#include "DeviceTypes.h"
#include "HidReports.h"

namespace fivrs::devices {

struct KnownHidDevice {
  uint16_t vendorId = 0;
  uint16_t productId = 0;  // 0: any product of the vendor
  DeviceKind kind = DeviceKind::SpaceMouse;
  PedalReportFormat pedalFormat = PedalReportFormat::KeyboardSwitch;
  const char* name = "";
};

// HID usage of the interface (0, 0 when the backend does not say).
struct HidUsage {
  uint16_t page = 0;
  uint16_t usage = 0;
};

// The entry for a device interface, or nothing. For a vendor-wide entry (3Dconnexion 0x256f,
// which also makes mice and keyboards) the interface must be a multi-axis controller; for
// keyboard-style pedals only their keyboard interface is taken, so a pedal is one device.
std::optional<KnownHidDevice> findKnownHidDevice(uint16_t vendorId, uint16_t productId, HidUsage usage,
                                                 int interfaceNumber);

}  // namespace fivrs::devices
