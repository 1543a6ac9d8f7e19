#include "KeyboardMouseDevice.h"

#include <QKeyEvent>
#include <QStringList>
#include <QWheelEvent>
#include <cmath>

namespace fivrs::devices {
namespace {

// Keys that are levels (held) rather than actions.
bool isHeldKey(int key) {
  switch (key) {
    case Qt::Key_W: case Qt::Key_S: case Qt::Key_A: case Qt::Key_D: case Qt::Key_Q: case Qt::Key_E:
    case Qt::Key_Up: case Qt::Key_Down: case Qt::Key_Left: case Qt::Key_Right:
    case Qt::Key_C:
      return true;
    default:
      return false;
  }
}

bool isActionKey(int key) {
  switch (key) {
    case Qt::Key_Space: case Qt::Key_BracketLeft: case Qt::Key_BracketRight: case Qt::Key_Minus:
    case Qt::Key_Plus: case Qt::Key_Equal: case Qt::Key_B: case Qt::Key_I:
      return true;
    default:
      return false;
  }
}

bool blockedByModifiers(Qt::KeyboardModifiers m) {
  return (m & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) != 0;
}

}  // namespace

KeyboardMouseDevice::KeyboardMouseDevice(QObject* parent)
    : InputDevice(QStringLiteral("keyboard"), tr("Keyboard and mouse"), DeviceKind::Keyboard,
                  kMotion | kClutch, parent) {
  setConnection(ConnectionState::Connected);  // a keyboard is always there
}

void KeyboardMouseDevice::setTranslationSpeed(double v) {
  if (std::isfinite(v) && v >= 0) translationSpeed_ = v;
  updateLevels();
}
void KeyboardMouseDevice::setRotationSpeed(double v) {
  if (std::isfinite(v) && v >= 0) rotationSpeed_ = v;
  updateLevels();
}
void KeyboardMouseDevice::setFineFactor(double f) {
  if (std::isfinite(f) && f > 0) fineFactor_ = f;
  updateLevels();
}
void KeyboardMouseDevice::setWheelStep(double mm) {
  if (std::isfinite(mm) && mm >= 0) wheelStepMm_ = mm;
}

QString KeyboardMouseDevice::helpText() {
  return tr("Drilling with the keyboard (click the 3D view first):\n"
            "  W / S          move the drill into / out of the screen\n"
            "  A / D          move left / right\n"
            "  Q / E          move down / up\n"
            "  Arrow keys     tilt the drill axis (up/down, left/right)\n"
            "  Shift          hold for fine motion (one fifth of the speed)\n"
            "  C              hold: clutch (the drill stays while the device moves)\n"
            "  Space          drill on / off (only without a foot pedal)\n"
            "  [ or -         smaller burr\n"
            "  ] or +         larger burr\n"
            "  B              cutting / diamond burr\n"
            "  I              irrigation on / off (cools the bone)\n"
            "  Ctrl + wheel   advance / retract the burr along its axis\n"
            "With a foot pedal attached, the pedal alone runs the drill. If the pedal or the haptic\n"
            "device is unplugged the drill stops and stays off until you turn it on again.");
}

bool KeyboardMouseDevice::eventFilter(QObject* watched, QEvent* event) {
  switch (event->type()) {
    case QEvent::ShortcutOverride: {
      // Claim our keys before a QAction shortcut with the same key can take them.
      auto* ke = static_cast<QKeyEvent*>(event);
      if (!blockedByModifiers(ke->modifiers()) && (isHeldKey(ke->key()) || isActionKey(ke->key()))) {
        ke->accept();
        return true;
      }
      break;
    }
    case QEvent::KeyPress:
    case QEvent::KeyRelease: {
      auto* ke = static_cast<QKeyEvent*>(event);
      const bool pressed = event->type() == QEvent::KeyPress;
      if (ke->key() == Qt::Key_Shift) {
        fine_ = pressed;
        updateLevels();
        return false;  // others may want Shift too
      }
      // A release always counts (the modifier may have been pressed after the key).
      if (pressed && blockedByModifiers(ke->modifiers())) return false;
      if (handleKey(ke->key(), pressed, ke->isAutoRepeat())) return true;
      break;
    }
    case QEvent::Wheel: {
      auto* we = static_cast<QWheelEvent*>(event);
      if (!(we->modifiers() & Qt::ControlModifier)) break;
      pendingAxialMm_ += wheelStepMm_ * we->angleDelta().y() / 120.0;
      return true;
    }
    case QEvent::FocusOut:
    case QEvent::WindowDeactivate:
    case QEvent::Hide:
      releaseAll();
      break;
    default:
      break;
  }
  return InputDevice::eventFilter(watched, event);
}

bool KeyboardMouseDevice::handleKey(int key, bool pressed, bool autoRepeat) {
  if (isHeldKey(key)) {
    if (autoRepeat) return true;  // held state is already known; repeats would flicker
    if (pressed) held_.insert(key); else held_.remove(key);
    updateLevels();
    return true;
  }
  if (!isActionKey(key)) return false;
  if (!pressed || autoRepeat) return true;  // one request per press
  switch (key) {
    case Qt::Key_Space: requestAction(DeviceAction::DrillToggle); break;
    case Qt::Key_BracketLeft: case Qt::Key_Minus: requestAction(DeviceAction::BurrPrevious); break;
    case Qt::Key_BracketRight: case Qt::Key_Plus: case Qt::Key_Equal:
      requestAction(DeviceAction::BurrNext);
      break;
    case Qt::Key_B: requestAction(DeviceAction::BurrTypeToggle); break;
    case Qt::Key_I: requestAction(DeviceAction::IrrigationToggle); break;
    default: break;
  }
  return true;
}

void KeyboardMouseDevice::releaseAll() {
  held_.clear();
  fine_ = false;
  updateLevels();
}

double KeyboardMouseDevice::takeAxialStepMm() {
  const double s = pendingAxialMm_;
  pendingAxialMm_ = 0.0;
  return s;
}

void KeyboardMouseDevice::updateLevels() {
  auto axis = [this](int plus, int minus) {
    return (held_.contains(plus) ? 1.0 : 0.0) - (held_.contains(minus) ? 1.0 : 0.0);
  };
  const double f = fine_ ? fineFactor_ : 1.0;
  const double t = translationSpeed_ * f, r = rotationSpeed_ * f;
  InputState& in = mutableInput();
  // Motion frame: x right, y up, z towards the viewer; W moves into the screen (-z).
  in.translationMmPerS = {t * axis(Qt::Key_D, Qt::Key_A), t * axis(Qt::Key_E, Qt::Key_Q),
                          t * axis(Qt::Key_S, Qt::Key_W)};
  // Up/Down tip the axis about the screen's x, Left/Right turn it about the screen's y.
  in.rotationRadPerS = {r * axis(Qt::Key_Down, Qt::Key_Up), r * axis(Qt::Key_Right, Qt::Key_Left), 0.0};
  in.clutch = held_.contains(Qt::Key_C);
}

QString KeyboardMouseDevice::detail() const {
  QStringList parts;
  if (input().clutch) parts << tr("clutch");
  if (!held_.isEmpty() && !(held_.size() == 1 && held_.contains(Qt::Key_C))) parts << tr("moving");
  if (fine_) parts << tr("fine");
  return parts.isEmpty() ? tr("idle") : parts.join(QStringLiteral(", "));
}

}  // namespace fivrs::devices
