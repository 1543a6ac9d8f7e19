#pragma once
// fivrs-session's controller: the anatomy, its output (a desktop window or the HMD's
// side-by-side lens-corrected frame), the drilling loop and devices (the workstation's own
// DrillSession), the HUD, the recording, and the supervision connection to the workstation.
#include <QElapsedTimer>
#include <QJsonObject>
#include <QObject>
#include <QPointer>
#include <QTimer>
#include <memory>

#include "SessionOptions.h"

class QWidget;

namespace fivrs { class RecordingCameras; }

namespace fivrs {
class Document;
class DrillDevices;
class DrillSoundPlayer;
class DrillSession;
class View3DWidget;
}  // namespace fivrs

namespace fivrs::session {

class InstructorLink;

class ControlChannel;
class EyeTrackingSession;
class SessionHud;
class SessionOutput;

class ImmersiveSession : public QObject {
  Q_OBJECT
 public:
  explicit ImmersiveSession(SessionOptions options, QObject* parent = nullptr);
  ~ImmersiveSession() override;

  // Connects to the workstation (when supervised), loads the anatomy, opens the output and
  // starts drilling (recording when asked). False with what went wrong in *error.
  bool start(QString* error);
  // Ends the session: drilling stops, the recording is closed, the screenshot saved, the
  // workstation told; then finished(exitCode). Safe to call more than once.
  void finish(int exitCode);

  View3DWidget* view() const;
  DrillSession* drill() const { return drill_; }
  EyeTrackingSession* eyeTracking() const { return eyes_; }
  int framesPresented() const { return frames_; }
  double frameRateHz() const { return frameHz_; }
  const SessionOptions& options() const { return options_; }

 signals:
  void finished(int exitCode);
  void logged(const QString& text);

 private:
  bool connectControl(QString* error);
  bool loadAnatomy(QString* error);
  bool startDrilling(QString* error);
  void onFrame();
  void onState();
  void onMessage(const QJsonObject& message);
  void handleCommand(const QJsonObject& command);
  void sendHeartbeat();
  void updateHud();
  void pollEyeTracker();
  void startCameras();
  void captureCameras();
  void log(const QString& text);
  QJsonObject eyeTrackerJson() const;
  // The nearest critical structure's name for the heartbeat; empty when none is known.
  QString nearestStructure() const;

  SessionOptions options_;
  std::unique_ptr<Document> document_;
  std::unique_ptr<SessionOutput> output_;
  std::unique_ptr<SessionHud> hud_;
  EyeTrackingSession* eyes_ = nullptr;
  std::unique_ptr<RecordingCameras> cameras_;
  QTimer cameraTimer_;
  DrillSession* drill_ = nullptr;
  DrillDevices* devices_ = nullptr;
  // The drill sound and the critical-structure cue (optional equipment: silent without an
  // audio output; the session runs the same).
  DrillSoundPlayer* sound_ = nullptr;
  ControlChannel* control_ = nullptr;
  InstructorLink* instructor_ = nullptr;  // with the drill session: mirror, messages, pause
  bool welcomed_ = false;
  QTimer frameTimer_, heartbeatTimer_, durationTimer_;
  QElapsedTimer clock_, frameClock_, recordingClock_;
  int frames_ = 0, framesAtLastRate_ = 0;
  double frameHz_ = 0.0;
  qint64 heartbeatSeq_ = 0;
  QString status_;
  bool finishing_ = false;
};

}  // namespace fivrs::session
