#pragma once
// libusb hotplug notifications on a small thread of their own. It only says "something on USB
// changed": the device monitor then enumerates, because a HID or joystick node appears a moment
// after the USB device itself. start() fails cleanly (and says why) where libusb cannot start or
// has no hotplug support, e.g. in a container without /dev/bus/usb.
#include <QString>
#include <atomic>
#include <functional>
#include <thread>

struct libusb_context;

namespace fivrs::devices {

class UsbHotplug {
 public:
  using Callback = std::function<void()>;  // called on the hotplug thread

  UsbHotplug() = default;
  ~UsbHotplug() { stop(); }
  UsbHotplug(const UsbHotplug&) = delete;
  UsbHotplug& operator=(const UsbHotplug&) = delete;

  bool start(Callback onChange, QString* whyNot = nullptr);
  void stop();
  bool isRunning() const { return running_.load(); }

 private:
  void notify() { if (onChange_) onChange_(); }

  libusb_context* context_ = nullptr;
  int handle_ = 0;  // libusb_hotplug_callback_handle
  bool registered_ = false;
  Callback onChange_;
  std::thread thread_;
  std::atomic<bool> running_{false};
};

}  // namespace fivrs::devices
