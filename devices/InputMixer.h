#pragma once
// Combines every input device into the one sim::DrillInput the haptic thread reads, and is the
// only place the drill's safety rules live:
//  - with a foot pedal attached the pedal alone turns the drill on (depth above a small threshold,
//    or its switch) and sets the speed; the keyboard toggle is ignored;
//  - with no pedal the drill runs only by the drill toggle (Space), at a settable default speed;
//  - when a pedal or haptic device goes away, drillOn=false and commandDeviceConnected=false are
//    published at once (the simulation stops the drill in its next tick), the toggle is cleared,
//    and the drill stays off until the user turns it on again: a pedal that comes back, or was
//    held down all along, must be released and pressed again.
// The goal pose follows the first connected haptic device (through the HapticWorkspace, with
// clutch re-anchoring); without one it integrates the velocity devices (keyboard, SpaceMouse in
// drill mode) in the motion frame. Any device's clutch holds the goal; the stylus' camera button
// (button 2) holds it too, and the stylus' motion goes to cameraMotion instead.
// The mixer is the single writer of the LatestValue. It runs on the thread that owns the devices
// (the GUI thread); tick() is public so tests drive it without a timer.
#include <QElapsedTimer>
#include <QList>
#include <QObject>
#include <QPointer>
#include <QSet>
#include <QTimer>
#include <optional>
#include <vector>

#include "GoalTracker.h"
#include "InputDevice.h"
#include "sim/streams/Burr.h"
#include "sim/streams/DrillInput.h"
#include "sim/streams/LatestValue.h"

namespace fivrs::devices {

class InputMixer : public QObject {
  Q_OBJECT
 public:
  explicit InputMixer(sim::LatestValue<sim::DrillInput>* output = nullptr, QObject* parent = nullptr);

  enum class WorkspaceAnchor { Absolute, KeepGoal };  // see setHapticWorkspace

  // Devices are not owned; one that is destroyed counts as disconnected.
  void addDevice(InputDevice* device);
  void removeDevice(InputDevice* device);
  QList<InputDevice*> devices() const;

  // Settings.
  void setDefaultSpeed(double speed);                    // no-pedal speed, clamped 0..1 (default 1)
  double defaultSpeed() const { return defaultSpeed_; }
  void setPedalThreshold(double threshold);              // pressed above this (default 0.05)
  // With a haptic device attached its pose wins on the next tick; place it with the workspace.
  // With a KeepGoal workspace the stylus re-anchors on the new goal (a session placing the drill).
  void setGoal(const Pose& goal) {
    tracker_.setGoal(goal);
    if (anchor_ == WorkspaceAnchor::KeepGoal) tracker_.detachAbsolute();
    publish();
  }
  void setGoalBounds(const Vec3& lo, const Vec3& hi) { tracker_.setBounds(lo, hi); publish(); }
  void setMotionFrame(const Quat& cameraToLps) { tracker_.setMotionFrame(cameraToLps); }
  // The haptic device's workspace mapping; its rotation also turns the force back into the device
  // frame. Absolute: the mapping places the stylus exactly (its offset counts). KeepGoal: the
  // offset is re-computed on the next tick so the drill continues from its current goal, as after
  // a clutch (a device that attaches mid-session never makes the drill jump).
  void setHapticWorkspace(const HapticWorkspace& workspace, WorkspaceAnchor anchor = WorkspaceAnchor::Absolute);
  const HapticWorkspace& hapticWorkspace() const { return tracker_.workspace(); }
  void setBurr(const sim::Burr& burr) { burr_ = burr; }  // sync with the simulation, no signal
  const sim::Burr& burr() const { return burr_; }
  // The sizes the burr keys and buttons cycle through (a session's burr set; default all four).
  void setBurrSizes(std::vector<double> sizesMm);

  // Polls the devices and publishes every intervalMs (default 4 ms, 250 Hz).
  void start(int intervalMs = 4);
  void stop();
  // One step: poll every device, combine, publish. dtS is clamped to 50 ms so a stalled GUI
  // thread never turns into a jump of the goal.
  void tick(double dtS);

  // The drill toggle as a GUI button would use it (same rules as the Space key).
  void toggleDrill();
  // Saline at the burr (the I key, or the Drill dock): cools it (sim/ThermalModel.h).
  void setIrrigation(bool on);
  bool irrigation() const { return irrigation_; }

  const sim::DrillInput& current() const { return current_; }
  bool pedalAttached() const;
  bool hapticAttached() const;
  const QString& statusMessage() const { return status_; }

 signals:
  void drillOnChanged(bool on);
  void irrigationChanged(bool on);
  void statusMessageChanged(const QString& message);
  // A pedal or haptic device went away while it commanded the drill: say so in the GUI.
  void commandDeviceLost(const QString& message);
  // The user asked for another burr; the app hands it to the simulation as a command.
  void burrChangeRequested(const fivrs::sim::Burr& burr);
  // SpaceMouse in camera mode, or a haptic stylus with its camera button held (motion frame; the
  // app moves the 3D view's camera).
  void cameraMotion(const fivrs::Vec3& translationMmPerS, const fivrs::Vec3& rotationRadPerS, double dtS);

 private:
  struct Entry {
    QPointer<InputDevice> device;
    const QObject* key = nullptr;  // QPointer is already null when destroyed() arrives
    quint64 serial = 0;         // identity that survives the device's destruction
    uint32_t capabilities = 0;  // cached: a destroyed device can no longer be asked
    DeviceKind kind = DeviceKind::Keyboard;
    QString name;
    bool connected = false;     // as last seen, to act on each edge once
    bool polled = false;        // read at least once since it connected: its levels are real
  };
  struct PedalReading {
    bool attached = false;
    double value = 0.0;
    bool settled = true;  // every attached pedal has been read since it connected
    QString name;
    QString notArmedName;  // a pedal that cannot arm yet, and why (InputDevice::notArmedReason)
    QString notArmedWhy;
  };
  Entry* find(const QObject* device);
  void onConnectionChanged(Entry& entry);
  void onDeviceGone(Entry& entry, const QString& why);
  void onAction(DeviceAction action);
  void stepBurr(int direction);
  PedalReading readPedals() const;
  InputDevice* hapticDevice() const;
  void updateGoal(double dtS);
  void addStylusCameraMotion(const Pose& devicePose, double dtS, Vec3* v, Vec3* w);
  void publish();
  void updateStatus();

  sim::LatestValue<sim::DrillInput>* output_;
  QList<Entry> entries_;
  quint64 nextSerial_ = 1;
  QSet<quint64> lost_;  // command devices gone and neither back nor acknowledged by the user
  QString lostMessage_;
  GoalTracker tracker_;
  sim::Burr burr_;
  std::vector<double> burrSizes_{sim::kBurrDiametersMm.begin(), sim::kBurrDiametersMm.end()};
  sim::DrillInput current_;
  QString status_;
  QTimer timer_;
  QElapsedTimer clock_;
  double defaultSpeed_ = 1.0;
  double threshold_ = 0.05;
  bool toggle_ = false;       // the keyboard drill toggle (no pedal)
  bool irrigation_ = false;
  bool pedalArmed_ = false;   // the pedal was seen released since it attached / since a loss
  bool hadPedal_ = false;
  bool hadHaptic_ = false;
  WorkspaceAnchor anchor_ = WorkspaceAnchor::Absolute;
  std::optional<Pose> cameraStylus_;  // the stylus (patient frame) at the last camera tick
};

}  // namespace fivrs::devices
