#include "DrillDevices.h"

#include "DrillSession.h"
#include "devices/DeviceMonitor.h"
#include "devices/HapticDevice.h"
#include "devices/HapticWorkspaceSettings.h"
#include "devices/InputMixer.h"
#include "devices/KeyboardMouseDevice.h"

namespace fivrs {

DrillDevices::DrillDevices(DrillSession* session, QObject* keyTarget, QObject* parent)
    : QObject(parent),
      session_(session),
      keyboard_(new devices::KeyboardMouseDevice(this)),
      monitor_(new devices::DeviceMonitor({}, this)) {
  keyTarget->installEventFilter(keyboard_);
  session_->mixer()->addDevice(keyboard_);
  // Foot pedals, SpaceMice and haptic devices as they are plugged in (libusb hot-plug, or a
  // periodic scan where that is not available).
  connect(monitor_, &devices::DeviceMonitor::deviceAdded, this, [this](devices::InputDevice* d) {
    session_->mixer()->addDevice(d);
    if (auto* haptic = qobject_cast<devices::HapticDevice*>(d)) {
      session_->setHapticDevice(haptic);
      useSavedWorkspace(haptic);
    }
    emit deviceConnected(d);
  });
  monitor_->start();
}

void DrillDevices::useSavedWorkspace(devices::HapticDevice* haptic) {
  // The lab's mapping for this kind of device (QSettings, HapticWorkspaceSettings), else the one
  // that suits the device's axes; unless it fixes the offset, the stylus starts where the drill is.
  devices::HapticWorkspaceSettings fallback;
  fallback.mapping = haptic->defaultWorkspace();
  QSettings settings;
  QString warning;
  const devices::HapticWorkspaceSettings saved =
      devices::HapticWorkspaceSettings::load(settings, haptic->workspaceKey(), fallback, &warning);
  if (!warning.isEmpty()) qWarning("%s", qPrintable(warning));
  session_->mixer()->setHapticWorkspace(saved.mapping, saved.absoluteOffset
                                                           ? devices::InputMixer::WorkspaceAnchor::Absolute
                                                           : devices::InputMixer::WorkspaceAnchor::KeepGoal);
}

}  // namespace fivrs
