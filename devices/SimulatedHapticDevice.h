#pragma once
// A virtual stylus for machines without a haptic device, and for tests: its pose is set
// directly or by a script, it records the last force it was commanded, and it can be unplugged
// to exercise the mixer's safety path.
#include <QElapsedTimer>
#include <atomic>
#include <functional>
#include <mutex>

#include "HapticDevice.h"

namespace fivrs::devices {

class SimulatedHapticDevice : public HapticDevice {
  Q_OBJECT
 public:
  using Script = std::function<Pose(double timeS)>;

  explicit SimulatedHapticDevice(QObject* parent = nullptr);

  void setStylusPose(const Pose& pose);
  void setClutch(bool held);
  void setCameraButton(bool held);
  void pressButton(DeviceAction action) { requestAction(action); }
  // The stylus follows script(t). realTime: t advances with the wall clock on every poll();
  // otherwise only advance() moves it (deterministic tests).
  void setScript(Script script, bool realTime = true);
  void advance(double dtS);
  double scriptTime() const { return scriptTimeS_; }

  void unplug(const QString& reason = {});
  void plugIn();

  void setMaxForceN(double n) { maxForceN_ = n; }
  void setMaxStiffnessNPerMm(double k) { maxStiffness_ = k; }
  double maxForceN() const override { return maxForceN_; }
  double maxStiffnessNPerMm() const override { return maxStiffness_; }

  Vec3 lastForce() const;
  quint64 forceCommandCount() const { return forceCount_.load(std::memory_order_relaxed); }

  void poll() override;
  QString detail() const override;

 protected:
  void applyForce(const Vec3& forceN) override;

 private:
  void runScript();

  Script script_;
  bool realTime_ = false;
  QElapsedTimer clock_;
  double scriptTimeS_ = 0.0;
  Pose stylus_;
  bool clutch_ = false;
  bool camera_ = false;
  std::atomic<double> maxForceN_{3.3};  // a Touch/Omni class device
  double maxStiffness_ = 1.0;           // N/mm
  mutable std::mutex forceMutex_;
  Vec3 lastForce_{0, 0, 0};
  std::atomic<quint64> forceCount_{0};
  std::atomic<bool> plugged_{true};
};

}  // namespace fivrs::devices
