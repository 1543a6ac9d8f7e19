#include "UsbHotplug.h"

#include <libusb.h>
#include <sys/time.h>

namespace fivrs::devices {

bool UsbHotplug::start(Callback onChange, QString* whyNot) {
  stop();
  auto fail = [&](const QString& why) {
    if (whyNot) *whyNot = why;
    if (context_) libusb_exit(context_);
    context_ = nullptr;
    onChange_ = nullptr;
    return false;
  };
  const int rc = libusb_init(&context_);
  if (rc != LIBUSB_SUCCESS) {
    context_ = nullptr;
    return fail(QStringLiteral("libusb could not start: %1").arg(QString::fromUtf8(libusb_strerror(rc))));
  }
  if (!libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG)) return fail(QStringLiteral("libusb has no hotplug support here"));
  onChange_ = std::move(onChange);
  auto callback = [](libusb_context*, libusb_device*, libusb_hotplug_event, void* self) -> int {
    static_cast<UsbHotplug*>(self)->notify();
    return 0;  // stay registered
  };
  libusb_hotplug_callback_handle handle = 0;
  const int reg = libusb_hotplug_register_callback(
      context_, static_cast<libusb_hotplug_event>(LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED | LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT),
      LIBUSB_HOTPLUG_NO_FLAGS, LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY, callback,
      this, &handle);
  if (reg != LIBUSB_SUCCESS)
    return fail(QStringLiteral("libusb hotplug registration failed: %1").arg(QString::fromUtf8(libusb_strerror(reg))));
  handle_ = handle;
  registered_ = true;
  running_ = true;
  thread_ = std::thread([this] {
    while (running_.load()) {
      timeval tv{0, 200 * 1000};  // bounds how long stop() waits
      libusb_handle_events_timeout_completed(context_, &tv, nullptr);
    }
  });
  return true;
}

void UsbHotplug::stop() {
  if (!context_) return;
  running_ = false;
  // Deregistering also wakes the event thread, so the join below is quick.
  if (registered_) libusb_hotplug_deregister_callback(context_, handle_);
  registered_ = false;
  if (thread_.joinable()) thread_.join();
  libusb_exit(context_);
  context_ = nullptr;
  onChange_ = nullptr;
}

}  // namespace fivrs::devices
