#pragma once
// A force-feedback stylus: an absolute pose in its own workspace (mm, the device's axes), buttons,
// and a force command. The mixer maps the pose into the anatomy (HapticWorkspace) and tells the
// device the mapping's rotation, so the force the simulation computes in the patient frame is
// rendered in the device's own frame. setForce is the one call made from the haptic thread:
// implementations keep it lock-free and never touch Qt objects there.
#include "HapticWorkspace.h"
#include "InputDevice.h"
#include "sim/streams/LatestValue.h"

namespace fivrs::devices {

class HapticDevice : public InputDevice {
  Q_OBJECT
 public:
  // The force in the patient frame: rotated into the device frame, clamped to maxForceN()
  // (direction kept); a non-finite force becomes zero. Called from one thread (the haptic thread).
  void setForce(const Vec3& forceN);
  // The largest force the device may be asked for, and the stiffest virtual spring it renders
  // without buzzing; the simulation clamps its coupling to both.
  virtual double maxForceN() const = 0;
  virtual double maxStiffnessNPerMm() const = 0;
  // The workspace mapping that suits the device's axes when the lab has saved none, and the key
  // its saved mapping is stored under (HapticWorkspaceSettings).
  virtual HapticWorkspace defaultWorkspace() const { return devices::defaultWorkspace(HapticFrame::Patient); }
  virtual QString workspaceKey() const { return QStringLiteral("simulated"); }

  // The workspace's device -> patient rotation (GUI thread; the mixer sets it with the mapping).
  void setWorkspaceRotation(const Quat& deviceToPatient);

  static Vec3 clampForce(const Vec3& forceN, double maxN);

 protected:
  HapticDevice(const QString& id, const QString& name, QObject* parent);
  virtual void applyForce(const Vec3& forceN) = 0;  // device frame, already clamped; any thread

 private:
  sim::LatestValue<Quat> rotation_{Quat{0, 0, 0, 1}};  // GUI thread -> haptic thread
};

}  // namespace fivrs::devices
