#pragma once
// What the real haptic back-ends (OpenHaptics, Force Dimension) share: a servo loop on a thread
// of its own at the device's rate (1 kHz) that reads the stylus and renders the newest force, and
// the hand-over between that loop, the haptic (simulation) thread and the GUI thread, all without
// locks (triple buffers):
//   servo -> GUI:     pose (mm, device frame), buttons, frame count   (read by poll())
//   haptic -> servo:  the force (device frame, clamped) and when it was commanded
//   servo -> GUI:     one device error, reported once; the loop stops rendering
// poll() turns an error into ConnectionState::Error with a sentence that says what to do, which the
// mixer turns into "drill off" in the same tick. A force older than kStaleForceMs (the simulation
// stopped or stalled) is rendered as zero, and a loop that stops delivering samples for
// stallTimeoutMs() counts as lost communication.
#include <QElapsedTimer>
#include <atomic>
#include <chrono>
#include <string>

#include "HapticDevice.h"

namespace fivrs::devices {

enum class HapticFault {
  CommunicationLost,  // cable, power, USB/Ethernet, the vendor daemon
  OverTemperature,    // the motors are too warm: the device turned its forces off
  NotCalibrated,      // the encoders need calibrating (inkwell, vendor tool)
  DeviceFault,        // the device's own safety or amplifier fault
  Other,
};

class HapticServoDevice : public HapticDevice {
  Q_OBJECT
 public:
  static constexpr int kStaleForceMs = 100;

  double maxForceN() const override { return maxForceN_.load(std::memory_order_relaxed); }
  double maxStiffnessNPerMm() const override { return maxStiffness_.load(std::memory_order_relaxed); }
  QString detail() const override;

  void poll() override;
  // The monitor saw it again (or a re-scan asked): close whatever is open and open it again.
  bool reconnect(const QString& path) override;
  void markDisconnected(const QString& reason) override;

  // Which stylus buttons clutch (bit 0 = button 1; default button 1). All are in buttons().
  void setClutchButtonMask(uint32_t mask) { clutchMask_ = mask; }
  // Which buttons move the camera instead of the drill (default button 2; 0: none).
  void setCameraButtonMask(uint32_t mask) { cameraMask_ = mask; }
  uint32_t buttons() const { return buttons_; }  // as of the last poll()
  quint64 servoFrames() const { return frames_.load(std::memory_order_relaxed); }
  // The servo loop stopped on a fault that the next poll() reports (any thread).
  bool faulted() const { return faultState_.load(std::memory_order_acquire) == kFaultReady; }
  void setStallTimeoutMs(int ms) { stallTimeoutMs_ = ms; }
  int stallTimeoutMs() const { return stallTimeoutMs_; }

  // The sentence shown for a fault: what happened and what to do; `vendorDetail` is appended.
  static QString faultMessage(HapticFault fault, const QString& vendorDetail);

 protected:
  HapticServoDevice(const QString& id, const QString& name, QObject* parent);
  // Opens the device and starts its servo loop; false with *error (a full sentence) when it
  // cannot. closeDevice stops the loop (joins it) before it closes the device, and must be safe
  // to call when nothing is open. Subclasses call closeDevice() in their destructor.
  virtual bool openDevice(QString* error) = 0;
  virtual void closeDevice() = 0;
  // Opens through openDevice and sets the connection state; the back-ends' factories call it.
  bool open(QString* error = nullptr);

  // Before the loop starts (openDevice): the device's limits.
  void setLimits(double maxForceN, double maxStiffnessNPerMm);
  // Servo thread: one frame's reading, and the force to render now (zero when stale or faulted).
  void publishSample(const Pose& poseMm, uint32_t buttons);
  Vec3 servoForce();
  // Servo thread: the first fault wins; the loop should stop rendering after reporting it.
  void reportFault(HapticFault fault, const QString& vendorDetail);

  void applyForce(const Vec3& forceN) override;

 private:
  struct Sample {
    Pose pose;
    uint32_t buttons = 0;
  };
  struct ForceCommand {
    Vec3 force{0, 0, 0};
    std::chrono::steady_clock::rep time = 0;  // steady_clock ticks; 0: never commanded
  };
  static constexpr int kNoFault = 0, kFaultWriting = 1, kFaultReady = 2;

  void resetExchange();

  // Set on the GUI thread at every open, read by the haptic and servo threads.
  std::atomic<double> maxForceN_{0.0};
  std::atomic<double> maxStiffness_{0.0};
  uint32_t clutchMask_ = 1;
  uint32_t cameraMask_ = 2;
  uint32_t buttons_ = 0;
  int stallTimeoutMs_ = 500;
  QElapsedTimer sinceSample_;
  bool opened_ = false;
  sim::LatestValue<Sample> samples_;
  sim::LatestValue<ForceCommand> force_;
  std::atomic<quint64> frames_{0};
  // Commands from before the latest open() are never rendered (the haptic thread is the force's
  // only writer, so open() cannot clear it).
  std::atomic<std::chrono::steady_clock::rep> openedAt_{0};
  std::atomic<int> faultState_{kNoFault};
  QString faultText_;  // written by the servo thread before faultState_ becomes kFaultReady
};

}  // namespace fivrs::devices
