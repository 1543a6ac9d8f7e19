#pragma once
// The part every hidapi device shares: open by path, read reports without blocking, and treat a
// failed read (hid_read returns -1 when the device is unplugged) as a disconnect.
#include <QString>
#include <cstdint>

#include "HidDeviceIds.h"
#include "InputDevice.h"

struct hid_device_;

namespace fivrs::devices {

struct HidDeviceInfo {
  QString path;
  uint16_t vendorId = 0;
  uint16_t productId = 0;
  QString product;
  QString serial;
  HidUsage usage;
  int interfaceNumber = -1;
};

class HidInputDevice : public InputDevice {
  Q_OBJECT
 public:
  ~HidInputDevice() override;

  const HidDeviceInfo& info() const { return info_; }
  // "hid:256f:c635:<serial or path>"
  static QString stableId(const HidDeviceInfo& info);
  // hid_init() once per process; false when hidapi cannot start (then no HID device exists).
  static bool ensureHidInit();

  void poll() override;
  void markDisconnected(const QString& reason) override;
  bool reconnect(const QString& path) override;

 protected:
  HidInputDevice(const HidDeviceInfo& info, DeviceKind kind, uint32_t capabilities, const QString& name,
                 QObject* parent);
  // One input report (report ID first for numbered reports).
  virtual void handleReport(const uint8_t* data, std::size_t size) = 0;
  // Called after the handle closed, so subclasses forget button edges.
  virtual void resetReports() {}

 private:
  bool openHandle();
  void closeHandle();

  HidDeviceInfo info_;
  hid_device_* handle_ = nullptr;
};

}  // namespace fivrs::devices
