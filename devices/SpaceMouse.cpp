#include "SpaceMouse.h"

namespace fivrs::devices {

SpaceMouse::SpaceMouse(const HidDeviceInfo& info, const QString& name, QObject* parent)
    : HidInputDevice(info, DeviceKind::SpaceMouse, kMotion | kClutch, name, parent) {}

void SpaceMouse::setMode(MotionTarget mode) {
  mutableInput().motionTarget = mode;
  updateMotion();
}

void SpaceMouse::setScaling(const SpaceMouseScaling& scaling) {
  scaling_ = scaling;
  updateMotion();
}

void SpaceMouse::handleReport(const uint8_t* data, std::size_t size) {
  if (!isConnected()) return;
  const uint32_t before = raw_.buttons;
  const int content = parseSpaceMouseReport(data, size, raw_);
  if (content & (kSpaceMouseTranslation | kSpaceMouseRotation)) updateMotion();
  if (!(content & kSpaceMouseButtons)) return;
  const uint32_t pressed = raw_.buttons & ~before;
  mutableInput().clutch = (raw_.buttons & map_.clutchMask) != 0;
  if (pressed & map_.burrNextMask) requestAction(DeviceAction::BurrNext);
  if (pressed & map_.burrPreviousMask) requestAction(DeviceAction::BurrPrevious);
  if (pressed & map_.drillToggleMask) requestAction(DeviceAction::DrillToggle);
}

void SpaceMouse::updateMotion() {
  if (!isConnected()) return;
  InputState& in = mutableInput();
  spaceMouseToMotion(raw_, scaling_, in.translationMmPerS, in.rotationRadPerS);
}

QString SpaceMouse::detail() const {
  QString s = mode() == MotionTarget::Camera ? tr("camera") : tr("drill");
  if (input().clutch) s += tr(", clutch");
  return s;
}

}  // namespace fivrs::devices
