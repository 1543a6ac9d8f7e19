#pragma once
// A force-feedback stylus: an absolute pose in its own workspace (mm), buttons, and a force
// command. The mixer maps the pose into the anatomy (HapticWorkspace); the simulation thread
// commands the force. setForce is the one call made from the haptic thread: implementations keep
// it lock-light and never touch Qt objects there.
#include "InputDevice.h"

namespace fivrs::devices {

class HapticDevice : public InputDevice {
  Q_OBJECT
 public:
  // Clamped to maxForceN() (direction kept); a non-finite force becomes zero. Thread-safe.
  void setForce(const Vec3& forceN);
  // The largest force the device may be asked for, and the stiffest virtual spring it renders
  // without buzzing; the simulation clamps its coupling to both.
  virtual double maxForceN() const = 0;
  virtual double maxStiffnessNPerMm() const = 0;

  static Vec3 clampForce(const Vec3& forceN, double maxN);

 protected:
  HapticDevice(const QString& id, const QString& name, QObject* parent);
  virtual void applyForce(const Vec3& forceN) = 0;  // already clamped; called from any thread
};

}  // namespace fivrs::devices
