#pragma once
// Who a Linux joystick node (/dev/input/jsN) is: its name and USB vendor:product as the kernel
// publishes them in sysfs (<sysfs>/class/input/jsN/device/{name,id/vendor,id/product}), and the
// joystick-class foot pedals devices/ recognises by those IDs. A gamepad or a SpaceMouse also
// appears as a joystick; only a known pedal, or one the user assigned, is used as a pedal.
// Sources for the IDs: the Linux/BSD USB ID tables (NetBSD usbdevs: CH Products 068e:00f2 "Pro
// Pedals"), linux-hardware.org probes (Saitek 06a3:0763 "Pro Flight Rudder Pedals") and game
// input databases (Rewired's definitions: Saitek 06a3:0763/0764/0765, Thrustmaster T.Flight
// Rudder Pedals 044f:b679, CH Pro Pedals 068e:00f2). None of these has been tried on a real pedal
// here: the IDs are as those tables give them.
#include <QString>
#include <cstdint>
#include <optional>

namespace fivrs::devices {

struct JoystickIdentity {
  QString node;  // /dev/input/js0
  QString name;  // the kernel's name for the device ("Saitek Pro Flight Rudder Pedals"), may be empty
  uint16_t vendorId = 0;
  uint16_t productId = 0;

  bool hasUsbIds() const { return vendorId != 0 || productId != 0; }
  // "06a3:0763", or "no USB IDs" (a virtual or non-USB joystick).
  QString usbIdText() const;
  // What the user's choices (use as pedal, calibration) are saved under: "06a3-0763", so the same
  // model keeps them whichever jsN it gets; without IDs the name, else the node's file name.
  QString settingsKey() const;
  // "Saitek Pro Flight Rudder Pedals (06a3:0763)"; the node when there is no name.
  QString describe() const;
  bool sameDevice(const JoystickIdentity& other) const {
    return vendorId == other.vendorId && productId == other.productId && name == other.name;
  }
};

// Reads the node's identity under `sysfsRoot` ("/sys"; a temporary folder in tests). Whatever
// sysfs does not have stays empty/zero: a missing entry is not an error, it is an unknown joystick.
JoystickIdentity readJoystickIdentity(const QString& sysfsRoot, const QString& nodePath);

struct KnownJoystickPedal {
  uint16_t vendorId = 0;
  uint16_t productId = 0;
  // The axis that runs the drill: on rudder pedals a toe brake (it rests at one end; the rudder
  // axis rests in the middle and must not be used).
  int speedAxis = 0;
  const char* name = "";
};

std::optional<KnownJoystickPedal> findKnownJoystickPedal(uint16_t vendorId, uint16_t productId);

}  // namespace fivrs::devices
