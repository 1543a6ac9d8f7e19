#pragma once
// The keyboard (and the mouse wheel) as a drilling device, for machines without a SpaceMouse or
// haptic device. The app installs it as an event filter on the 3D view, not on the application,
// so typing in a text field never moves the drill. Keys with Ctrl/Alt/Meta pass through so the
// app's shortcuts keep working; losing focus releases every held key (a key release that goes to
// another window must not leave the drill moving).
#include <QSet>

#include "InputDevice.h"

namespace fivrs::devices {

class KeyboardMouseDevice : public InputDevice {
  Q_OBJECT
 public:
  explicit KeyboardMouseDevice(QObject* parent = nullptr);

  void setTranslationSpeed(double mmPerS);  // default 10 mm/s
  void setRotationSpeed(double radPerS);    // default 0.5 rad/s
  void setFineFactor(double factor);        // Shift multiplies speeds by this (default 0.2)
  void setWheelStep(double mm);             // Ctrl+wheel advance per notch (default 0.5 mm)
  double translationSpeed() const { return translationSpeed_; }
  double rotationSpeed() const { return rotationSpeed_; }

  // The bindings, for the app's Help (plain text, one binding a line).
  static QString helpText();

  bool eventFilter(QObject* watched, QEvent* event) override;
  double takeAxialStepMm() override;
  QString detail() const override;
  // Forget every held key (focus left the view).
  void releaseAll();

 private:
  bool handleKey(int key, bool pressed, bool autoRepeat);
  void updateLevels();

  QSet<int> held_;
  bool fine_ = false;
  double translationSpeed_ = 10.0;
  double rotationSpeed_ = 0.5;
  double fineFactor_ = 0.2;
  double wheelStepMm_ = 0.5;
  double pendingAxialMm_ = 0.0;
};

}  // namespace fivrs::devices
