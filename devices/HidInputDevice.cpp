#include "HidInputDevice.h"

#include <hidapi.h>

#include <mutex>

namespace fivrs::devices {
namespace {

constexpr int kMaxReportsPerPoll = 64;  // a SpaceMouse sends ~60 reports/s; never starve the GUI
constexpr std::size_t kReportBytes = 64;

QString hidErrorText(hid_device* dev) {
  const wchar_t* e = hid_error(dev);
  return e ? QString::fromWCharArray(e) : QString();
}

}  // namespace

bool HidInputDevice::ensureHidInit() {
  static std::once_flag once;
  static bool ok = false;
  // hid_exit() is never called: it would invalidate handles other devices may still hold, and
  // hidapi's state lives for the process anyway.
  std::call_once(once, [] { ok = hid_init() == 0; });
  return ok;
}

QString HidInputDevice::stableId(const HidDeviceInfo& info) {
  return QStringLiteral("hid:%1:%2:%3")
      .arg(info.vendorId, 4, 16, QLatin1Char('0'))
      .arg(info.productId, 4, 16, QLatin1Char('0'))
      .arg(info.serial.isEmpty() ? info.path : info.serial);
}

HidInputDevice::HidInputDevice(const HidDeviceInfo& info, DeviceKind kind, uint32_t capabilities,
                               const QString& name, QObject* parent)
    : InputDevice(stableId(info), name, kind, capabilities, parent), info_(info) {
  openHandle();
}

HidInputDevice::~HidInputDevice() { closeHandle(); }

bool HidInputDevice::openHandle() {
  closeHandle();
  if (!ensureHidInit()) {
    setConnection(ConnectionState::Error, tr("hidapi could not start"));
    return false;
  }
  if (info_.path.isEmpty()) {
    setConnection(ConnectionState::Error, tr("no device path"));
    return false;
  }
  handle_ = hid_open_path(info_.path.toLocal8Bit().constData());
  if (!handle_) {
    QString why = hidErrorText(nullptr);
    if (why.isEmpty() || why.contains(QLatin1String("ermission")))
      why = tr("cannot open %1 (permission? add a udev rule for %2:%3)")
                .arg(info_.path)
                .arg(info_.vendorId, 4, 16, QLatin1Char('0'))
                .arg(info_.productId, 4, 16, QLatin1Char('0'));
    setConnection(ConnectionState::Error, why);
    return false;
  }
  setConnection(ConnectionState::Connected);
  return true;
}

void HidInputDevice::closeHandle() {
  if (handle_) hid_close(handle_);
  handle_ = nullptr;
  resetReports();
}

void HidInputDevice::poll() {
  if (!handle_) return;
  uint8_t buf[kReportBytes];
  for (int i = 0; i < kMaxReportsPerPoll; ++i) {
    const int n = hid_read_timeout(handle_, buf, sizeof(buf), 0);
    if (n == 0) return;
    if (n < 0) {
      const QString why = hidErrorText(handle_);
      markDisconnected(why.isEmpty() ? tr("unplugged") : tr("unplugged (%1)").arg(why));
      return;
    }
    handleReport(buf, static_cast<std::size_t>(n));
  }
}

void HidInputDevice::markDisconnected(const QString& reason) {
  closeHandle();
  setConnection(ConnectionState::Disconnected, reason);
}

bool HidInputDevice::reconnect(const QString& path) {
  if (isConnected()) return true;
  if (!path.isEmpty()) info_.path = path;
  return openHandle();
}

}  // namespace fivrs::devices
