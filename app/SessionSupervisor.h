#pragma once
// The workstation's side of an immersive session: launches fivrs-session, listens for it on a
// private local socket, sends commands (recording, reset, burr, stop) and watches its heartbeat.
// A crash is seen when the process ends; a hang when it is silent for kHungAfterMs (Hung, said at
// once; the session is killed when it stays silent, or at Stop). Either way the recording files are checked: SWMR writing keeps them readable
// up to the last flush. A model without widgets: the Session dock is a view on it, tests drive
// it directly.
#include <QElapsedTimer>
#include <QJsonObject>
#include <QObject>
#include <QProcess>
#include <QStringList>
#include <QTimer>
#include <limits>

#include "app/session/SessionOptions.h"

#include <memory>

class QImage;
namespace fivrs::session {
class MirrorReader;
}

class QLocalServer;

namespace fivrs {

namespace session { class ControlChannel; }

class SessionSupervisor : public QObject {
  Q_OBJECT
 public:
  enum class State { Idle, Starting, Running, Stopping, Ended, Crashed, Hung, Killed, FailedToStart };
  Q_ENUM(State)

  // The newest heartbeat.
  struct Status {
    double frameHz = 0, hapticHz = 0, worstTickUs = 0;
    int frames = 0;
    bool drillOn = false, recording = false;
    qint64 recordingBytes = 0;
    QStringList recordingFiles;
    QString burr, warning, status;
    double sessionTimeS = 0;
    QString nearestStructure;  // the nearest critical structure (empty: none known) and its distance
    double nearestMm = -1;
    // The instructor's side (InstructorLink.h): drilling paused, the message on the HUD, the mirror.
    bool paused = false;
    QString instructorMessage;
    bool mirrorOn = false;
    qint64 mirrorFrames = 0;
    double mirrorHz = 0;
    // The eye tracker's, when the session has one: its state ("connected"...), message, gaze
    // samples so far, whether the calibration runs, and the last validation accuracy (NaN: none).
    QString eyeState, eyeMessage;
    qint64 eyeSamples = 0;
    bool calibrating = false;
    double validationDeg = std::numeric_limits<double>::quiet_NaN();
  };

  explicit SessionSupervisor(QObject* parent = nullptr);
  ~SessionSupervisor() override;  // stops a running session

  // fivrs-session next to the running executable, unless set.
  void setExecutable(const QString& path) { executable_ = path; }
  QString executable() const { return executable_; }
  // How long a started session may take to load its anatomy and send its first heartbeat.
  void setStartupTimeoutMs(int ms) { startupTimeoutMs_ = ms; }
  // How long a session that stopped responding may stay silent before it is killed.
  void setKillHungAfterMs(int ms) { killHungAfterMs_ = ms; }

  // Launches a session (options.controlSocket is set here). False with *error when one is
  // running or the socket cannot be opened; a process that fails to start reports FailedToStart.
  bool start(session::SessionOptions options, QString* error);
  // Asks the session to end (recording closed cleanly); it is killed if it has not ended after
  // `graceMs`.
  void stop(int graceMs = 5000);
  // Sends a command (ControlProtocol); returns its id, or -1 when no session is connected.
  int sendCommand(const QString& command, const QJsonObject& arguments = {});

  // The live mirror: the session puts what the trainee sees into shared memory at up to maxHz,
  // mirrorFrame() brings each frame here. False when no session is connected.
  bool startMirror(double maxHz = 10.0, int maxWidth = 640);
  void stopMirror();
  // The instructor's message in the trainee's HUD (empty clears it), and pausing the drill.
  int sendMessage(const QString& text, double seconds = 10.0);
  int setPaused(bool paused);

  State state() const { return state_; }
  bool running() const {
    return state_ == State::Starting || state_ == State::Running || state_ == State::Stopping || state_ == State::Hung;
  }
  const Status& status() const { return status_; }
  const session::SessionOptions& options() const { return options_; }
  // Recording files of the last session, and whether each opened after it ended.
  QStringList recordingFiles() const { return status_.recordingFiles; }
  qint64 pid() const;
  static QString stateText(State state);

 signals:
  void stateChanged(fivrs::SessionSupervisor::State state);
  void statusUpdated();
  void logged(const QString& line);
  void commandReplied(int id, bool ok, const QString& message);
  // After a session ended by itself, crashed or hung: its recording files were checked.
  void recordingChecked(int readable, int total, const QString& summary);
  // A mirror frame arrived (seq counts the session's frames: gaps are frames this side skipped),
  // delayMs after the session took it.
  void mirrorFrame(const QImage& frame, qint64 seq, qint64 delayMs);

 private:
  void setState(State s);
  void onConnection();
  void onMessage(const QJsonObject& message);
  void onFinished(int exitCode, QProcess::ExitStatus status);
  void watchdog();
  void killHung();
  void checkRecording();
  void readMirrorFrame();
  void log(const QString& line);

  QString executable_;
  int startupTimeoutMs_ = 60000;
  int killHungAfterMs_ = 10000;
  bool killed_ = false;
  session::SessionOptions options_;
  QProcess* process_ = nullptr;
  QLocalServer* server_ = nullptr;
  session::ControlChannel* channel_ = nullptr;
  State state_ = State::Idle;
  Status status_;
  QTimer watchdog_, killTimer_;
  QElapsedTimer sinceMessage_, sinceStart_;
  bool heard_ = false;
  int nextCommand_ = 1;
  std::unique_ptr<session::MirrorReader> mirror_;
  QString mirrorKey_;
};

}  // namespace fivrs
