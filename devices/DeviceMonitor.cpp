#include "DeviceMonitor.h"

#include <hidapi.h>

#include <QDir>
#include <QFileInfo>
#include <functional>

#include "ForceDimensionDevice.h"
#include "HidFootPedal.h"
#include "OpenHapticsDevice.h"
#include "PedalSettings.h"
#include "SpaceMouse.h"
#include "UsbHotplug.h"

namespace fivrs::devices {
namespace {

constexpr int kSettleMs = 400;         // a HID/joystick node appears a moment after the USB device
constexpr int kSecondLookMs = 1500;

QString fromWide(const wchar_t* s) { return s ? QString::fromWCharArray(s).trimmed() : QString(); }

// The system node a device reads from, when it is a file we can check.
QString nodePath(const InputDevice* d) {
  if (auto* js = qobject_cast<const JoystickPedal*>(d)) return js->path();
  if (auto* hid = qobject_cast<const HidInputDevice*>(d))
    return hid->info().path.startsWith(QLatin1String("/dev/")) ? hid->info().path : QString();
  return {};
}

}  // namespace

DeviceMonitor::DeviceMonitor(const DeviceMonitorOptions& options, QObject* parent)
    : QObject(parent), options_(options) {
  connect(&scanTimer_, &QTimer::timeout, this, &DeviceMonitor::periodicScan);
  settleTimer_.setSingleShot(true);
  connect(&settleTimer_, &QTimer::timeout, this, &DeviceMonitor::rescan);
}

DeviceMonitor::~DeviceMonitor() { stop(); }

void DeviceMonitor::start() {
  if (running_) return;
  running_ = true;
  QString why = tr("hotplug disabled");
  bool hotplug = false;
  if (options_.libusbHotplug) {
    hotplug_ = std::make_unique<UsbHotplug>();
    // Called on the hotplug thread: hand over to this object's thread and do nothing else there.
    hotplug = hotplug_->start([this] { QMetaObject::invokeMethod(this, [this] { scheduleRescan(); }, Qt::QueuedConnection); },
                              &why);
    if (!hotplug) hotplug_.reset();
  }
  backend_ = hotplug ? tr("libusb hotplug")
                     : tr("polling every %1 s (%2)").arg(options_.pollIntervalMs / 1000.0, 0, 'g', 2).arg(why);
  scanTimer_.start(hotplug ? options_.safetyScanMs : options_.pollIntervalMs);
  emit backendChanged(backend_);
  rescan();
}

void DeviceMonitor::stop() {
  scanTimer_.stop();
  settleTimer_.stop();
  if (hotplug_) hotplug_->stop();
  hotplug_.reset();
  running_ = false;
}

bool DeviceMonitor::hotplugActive() const { return hotplug_ && hotplug_->isRunning(); }

QList<InputDevice*> DeviceMonitor::devices() const {
  QList<InputDevice*> out;
  for (const auto& d : devices_)
    if (d) out.append(d.data());
  return out;
}

void DeviceMonitor::scheduleRescan() {
  if (!running_) return;
  settleTimer_.start(kSettleMs);
  QTimer::singleShot(kSecondLookMs, this, [this] {
    if (running_) rescan();
  });
}

void DeviceMonitor::rescan() { scan(true); }

void DeviceMonitor::periodicScan() {
  scan(!hapticClock_.isValid() || hapticClock_.elapsed() >= options_.hapticScanMs);
}

void DeviceMonitor::scan(bool haptics) {
  markMissing();
  if (options_.hid) scanHid();
  if (options_.joysticks) scanJoysticks();
  if (options_.haptics && haptics) scanHaptics();
}

void DeviceMonitor::scanHaptics() {
  hapticClock_.start();
  struct Backend {
    QString id;
    QString sdk;
    QString path;
    std::function<std::unique_ptr<HapticServoDevice>(const QString&, QString*)> open;
  };
  const Backend backends[] = {
      {QStringLiteral("haptic:openhaptics:default"), QStringLiteral("OpenHaptics"),
       options_.openHapticsLibrary.isEmpty()
           ? VendorLibrary::pathFromEnvironment(OpenHapticsApi::kEnvironmentVariable, OpenHapticsApi::kDefaultLibrary)
           : options_.openHapticsLibrary,
       [this](const QString& path, QString* error) -> std::unique_ptr<HapticServoDevice> {
         return OpenHapticsDevice::open(path, error, this);
       }},
      {QStringLiteral("haptic:forcedimension:default"), QStringLiteral("Force Dimension"),
       options_.forceDimensionLibrary.isEmpty()
           ? VendorLibrary::pathFromEnvironment(ForceDimensionApi::kEnvironmentVariable, ForceDimensionApi::kDefaultLibrary)
           : options_.forceDimensionLibrary,
       [this](const QString& path, QString* error) -> std::unique_ptr<HapticServoDevice> {
         return ForceDimensionDevice::open(path, error, this);
       }},
  };
  QStringList status;
  for (const Backend& b : backends) {
    if (InputDevice* existing = byId(b.id)) {
      if (!existing->isConnected()) existing->reconnect(b.path);
      status << QStringLiteral("%1: %2").arg(b.sdk, existing->isConnected() ? existing->displayName() : existing->statusMessage());
      continue;
    }
    QString why;
    if (std::unique_ptr<HapticServoDevice> device = b.open(b.path, &why)) {
      status << QStringLiteral("%1: %2").arg(b.sdk, device->displayName());
      adopt(device.release());
    } else {
      status << QStringLiteral("%1: %2").arg(b.sdk, why);
    }
  }
  if (status != hapticStatus_) {
    hapticStatus_ = status;
    emit hapticStatusChanged(hapticStatus_);
  }
}

InputDevice* DeviceMonitor::byId(const QString& id) const {
  for (const auto& d : devices_)
    if (d && d->id() == id) return d.data();
  return nullptr;
}

void DeviceMonitor::adopt(InputDevice* device) {
  devices_.append(device);
  emit deviceAdded(device);
}

void DeviceMonitor::scanHid() {
  if (!HidInputDevice::ensureHidInit()) return;
  hid_device_info* list = hid_enumerate(0, 0);
  for (hid_device_info* p = list; p; p = p->next) {
    if (!p->path) continue;
    const auto known = findKnownHidDevice(p->vendor_id, p->product_id, {p->usage_page, p->usage}, p->interface_number);
    if (!known) continue;
    HidDeviceInfo info;
    info.path = QString::fromLocal8Bit(p->path);
    info.vendorId = p->vendor_id;
    info.productId = p->product_id;
    info.product = fromWide(p->product_string);
    info.serial = fromWide(p->serial_number);
    info.usage = {p->usage_page, p->usage};
    info.interfaceNumber = p->interface_number;
    InputDevice* existing = byId(HidInputDevice::stableId(info));
    if (!existing) {
      // Replugged without a serial number: the same model under a new path is the same device.
      for (const auto& d : devices_) {
        auto* hid = qobject_cast<HidInputDevice*>(d.data());
        if (hid && !hid->isConnected() && hid->info().vendorId == info.vendorId && hid->info().productId == info.productId) {
          existing = hid;
          break;
        }
      }
    }
    if (existing) {
      if (!existing->isConnected()) existing->reconnect(info.path);
      continue;
    }
    const QString name = info.product.isEmpty() ? QString::fromUtf8(known->name) : info.product;
    if (known->kind == DeviceKind::SpaceMouse) adopt(new SpaceMouse(info, name, this));
    else adopt(new HidFootPedal(info, known->pedalFormat, name, this));
  }
  hid_free_enumeration(list);
}

void DeviceMonitor::scanJoysticks() {
  const QDir dir(options_.joystickDir);
  if (!dir.exists()) return;
  const QStringList names =
      dir.entryList({QStringLiteral("js*")}, QDir::System | QDir::Files | QDir::NoDotAndDotDot, QDir::Name);
  bool unusedChanged = false;
  for (const QString& n : names) {
    const QString path = dir.absoluteFilePath(n);
    if (unused_.contains(path)) continue;
    auto* existing = qobject_cast<JoystickPedal*>(byId(QStringLiteral("js:") + path));
    if (existing && existing->isConnected()) continue;
    const JoystickIdentity identity = readJoystickIdentity(options_.sysfsRoot, path);
    // The pedal that left this node came back: reopen it. Another joystick under the same node
    // (a gamepad plugged in meanwhile) goes through the rule below, never into the old pedal.
    if (existing && existing->identity().sameDevice(identity)) {
      existing->reconnect(path);
      continue;
    }
    const std::optional<JoystickMapping> mapping = pedalMapping(identity);
    if (!mapping) {
      unused_.insert(path, identity);
      unusedChanged = true;
      continue;
    }
    if (existing) {
      existing->setIdentity(identity);
      existing->setMapping(*mapping);
      existing->reconnect(path);
      continue;
    }
    auto* pedal = new JoystickPedal(path, *mapping, this);
    pedal->setIdentity(identity);
    adopt(pedal);
  }
  if (unusedChanged) emit unusedJoysticksChanged();
}

std::optional<JoystickMapping> DeviceMonitor::pedalMapping(const JoystickIdentity& identity) const {
  const std::unique_ptr<QSettings> settings = PedalSettings::openShared();
  const PedalSettings saved(*settings);
  const QString key = identity.settingsKey();
  const std::optional<KnownJoystickPedal> known = findKnownJoystickPedal(identity.vendorId, identity.productId);
  if (!known && !saved.useAsPedal(key)) return std::nullopt;
  JoystickMapping mapping = options_.joystickMapping;
  if (known) mapping.speedAxis = known->speedAxis;
  QString error;
  mapping = saved.apply(key, mapping, &error);
  if (!error.isEmpty()) qWarning("%s", qPrintable(error));
  return mapping;
}

bool DeviceMonitor::useJoystickAsPedal(const QString& node, QString* error) {
  const auto it = unused_.constFind(node);
  if (it == unused_.constEnd()) {
    if (error)
      *error = tr("%1 is not an unused joystick (it was unplugged, or it is a pedal already): look at the Devices "
                  "dock's list again.").arg(node);
    return false;
  }
  const JoystickIdentity identity = it.value();
  PedalSettings(*PedalSettings::openShared()).setUseAsPedal(identity.settingsKey(), true);
  unused_.remove(node);
  emit unusedJoysticksChanged();
  scanJoysticks();  // the same rule adopts it now that it is assigned
  return true;
}

bool DeviceMonitor::isAssigned(const JoystickPedal& pedal) {
  const JoystickIdentity& id = pedal.identity();
  return !id.node.isEmpty() && !findKnownJoystickPedal(id.vendorId, id.productId);
}

bool DeviceMonitor::stopUsingAsPedal(JoystickPedal* pedal, QString* error) {
  const qsizetype index = pedal ? devices_.indexOf(pedal) : -1;  // a null QPointer matches a gone device
  QString why;
  if (!pedal || index < 0) why = tr("That pedal is not one the device monitor found.");
  else if (!isAssigned(*pedal))
    why = tr("'%1' is a known foot pedal (%2): it is always used as one.").arg(pedal->displayName(), pedal->identity().usbIdText());
  if (!why.isEmpty()) {
    if (error) *error = why;
    return false;
  }
  PedalSettings(*PedalSettings::openShared()).setUseAsPedal(pedal->identity().settingsKey(), false);
  devices_.removeAt(index);
  pedal->markDisconnected(tr("no longer used as a pedal"));
  pedal->deleteLater();
  scanJoysticks();  // its node is an unused joystick now
  return true;
}

void DeviceMonitor::markMissing() {
  for (const auto& d : devices_) {
    if (!d || d->connectionState() == ConnectionState::Disconnected) continue;
    const QString node = nodePath(d.data());
    if (!node.isEmpty() && !QFileInfo::exists(node)) d->markDisconnected(tr("unplugged"));
  }
  // A joystick that left may come back as another device under the same node.
  bool unusedChanged = false;
  for (auto it = unused_.begin(); it != unused_.end();) {
    if (QFileInfo::exists(it.key())) {
      ++it;
    } else {
      it = unused_.erase(it);
      unusedChanged = true;
    }
  }
  if (unusedChanged) emit unusedJoysticksChanged();
}

}  // namespace fivrs::devices
