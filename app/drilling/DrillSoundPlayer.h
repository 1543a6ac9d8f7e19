#pragma once
// Plays the drill sound (sim::DrillSoundSynth) on the default audio output with Qt Multimedia.
// Sound is optional equipment: with no output device, no usable format or a failing sink the
// player stays silent, says why (unavailableReason()) and every call remains harmless.
//
// The sink runs on its own thread in pull mode, so a slow GUI frame (volume rendering on
// llvmpipe takes hundreds of ms) never starves it. The controls are atomics that the audio side
// reads once per block: no locks in the audio path, and every setter may be called from any
// thread (the GUI for the trigger and mute, the haptic loop for the force).
#include <QObject>
#include <QString>
#include <QThread>
#include <memory>

#include "sim/DrillSoundSynth.h"

namespace fivrs {

struct DrillSoundControls;  // DrillSoundSource.h

class DrillSoundPlayer : public QObject {
  Q_OBJECT
 public:
  // Looks for the default output and starts the sink (asynchronously, on the audio thread).
  // The sample rate in `params` is replaced by the device's.
  explicit DrillSoundPlayer(const sim::DrillSoundParams& params = {}, QObject* parent = nullptr);
  ~DrillSoundPlayer() override;

  // The drill's motor is on (foot pedal / button).
  void setRunning(bool running);
  bool running() const;
  // Contact force on the burr in newtons (magnitude); lowers the pitch, FIVRS eq. 1.
  void setCuttingForce(double newtons);
  double cuttingForce() const;
  // F_max of eq. 1: the connected device's maximum force.
  void setMaxForce(double newtons);
  double maxForce() const;  // 0 until set: the synth's default F_max
  // Fades the drill sound and the warning cue out / back in.
  void setMuted(bool muted);
  bool muted() const;
  // The critical-structure warning: a short two-tone beep over the drill sound.
  void playWarningCue();

  // True while a device is in use and no error has been reported; then the reason is empty.
  bool available() const { return available_; }
  QString unavailableReason() const { return reason_; }
  // The device's description, empty when none is used.
  QString deviceName() const { return deviceName_; }
  // Frames the sink has pulled so far: proof of life for tests and diagnostics.
  qint64 framesRendered() const;

 signals:
  // Only ever from available to unavailable (a sink error after start).
  void availabilityChanged(bool available, const QString& reason);

 private:
  void fail(const QString& reason);

  std::shared_ptr<DrillSoundControls> controls_;
  QThread thread_;
  bool available_ = false;
  QString reason_;
  QString deviceName_;
};

}  // namespace fivrs
