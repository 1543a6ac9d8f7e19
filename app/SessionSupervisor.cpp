#include "SessionSupervisor.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QImage>
#include <QFileInfo>
#include <QJsonArray>
#include <QLocalServer>
#include <QLocalSocket>
#include <QThread>
#include <atomic>

#include <H5Cpp.h>

#include "io/recording/RecordingFileReader.h"
#include "io/recording/SessionReader.h"
#include "app/session/ControlChannel.h"
#include "app/session/ControlProtocol.h"
#include "app/session/MirrorFrame.h"

namespace fivrs {

namespace {
std::atomic<int> serverCounter{0};
}

SessionSupervisor::SessionSupervisor(QObject* parent)
    : QObject(parent), executable_(QDir(QCoreApplication::applicationDirPath()).filePath("fivrs-session")) {
  watchdog_.setInterval(250);
  connect(&watchdog_, &QTimer::timeout, this, &SessionSupervisor::watchdog);
  killTimer_.setSingleShot(true);
  connect(&killTimer_, &QTimer::timeout, this, [this] {
    if (!process_ || process_->state() == QProcess::NotRunning) return;
    log(tr("The session did not end in time: killing it."));
    process_->kill();
  });
}

SessionSupervisor::~SessionSupervisor() {
  if (process_ && process_->state() != QProcess::NotRunning) {
    disconnect(process_, nullptr, this, nullptr);
    if (channel_) channel_->send(session::commandMessage(nextCommand_++, session::command::kStop));
    if (!process_->waitForFinished(5000)) {
      process_->kill();
      process_->waitForFinished(2000);
    }
  }
}

QString SessionSupervisor::stateText(State s) {
  switch (s) {
    case State::Idle: return tr("Not started");
    case State::Starting: return tr("Starting...");
    case State::Running: return tr("Running");
    case State::Stopping: return tr("Stopping...");
    case State::Ended: return tr("Ended");
    case State::Crashed: return tr("Crashed");
    case State::Hung: return tr("Not responding");
    case State::Killed: return tr("Killed (it stopped responding)");
    case State::FailedToStart: return tr("Failed to start");
  }
  return {};
}

qint64 SessionSupervisor::pid() const { return process_ ? process_->processId() : 0; }

bool SessionSupervisor::start(session::SessionOptions options, QString* error) {
  if (running()) {
    if (error) *error = tr("A session is running already; stop it first.");
    return false;
  }
  if (!QFileInfo(executable_).isExecutable()) {
    if (error) *error = tr("The session program '%1' is missing: build the fivrs-session target.").arg(executable_);
    return false;
  }
  delete server_;
  server_ = new QLocalServer(this);
  server_->setSocketOptions(QLocalServer::UserAccessOption);
  const QString name = QString("fivrs-session-%1-%2").arg(QCoreApplication::applicationPid()).arg(++serverCounter);
  QLocalServer::removeServer(name);
  if (!server_->listen(name)) {
    if (error) *error = tr("Cannot open the session's control socket: %1").arg(server_->errorString());
    return false;
  }
  connect(server_, &QLocalServer::newConnection, this, &SessionSupervisor::onConnection);
  options.controlSocket = server_->fullServerName();
  options_ = options;
  status_ = {};
  heard_ = false;
  killed_ = false;
  if (channel_) channel_->deleteLater();
  channel_ = nullptr;
  if (process_) process_->deleteLater();
  process_ = new QProcess(this);
  process_->setProcessChannelMode(QProcess::MergedChannels);
  connect(process_, &QProcess::readyRead, this, [this] {
    for (const QByteArray& line : process_->readAll().split('\n'))
      if (!line.trimmed().isEmpty() && !line.startsWith("fivrs-session: ")) log(QString::fromUtf8(line.trimmed()));
  });
  connect(process_, &QProcess::finished, this, &SessionSupervisor::onFinished);
  connect(process_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError e) {
    if (e != QProcess::FailedToStart) return;
    log(tr("Could not start %1: %2").arg(executable_, process_->errorString()));
    watchdog_.stop();
    setState(State::FailedToStart);
  });
  setState(State::Starting);
  log(tr("Starting: %1 %2").arg(QFileInfo(executable_).fileName(), options.toArguments().join(' ')));
  sinceStart_.start();
  sinceMessage_.start();
  watchdog_.start();
  process_->start(executable_, options.toArguments());
  return true;
}

void SessionSupervisor::stop(int graceMs) {
  if (!running()) return;
  if (state_ == State::Hung) {
    log(tr("Stopping a session that does not respond: killing it."));
    killHung();
    return;
  }
  setState(State::Stopping);
  if (channel_ && channel_->connected()) channel_->send(session::commandMessage(nextCommand_++, session::command::kStop));
  else if (process_) process_->terminate();  // SIGTERM: the session ends the normal way
  killTimer_.start(graceMs);
}

int SessionSupervisor::sendCommand(const QString& command, const QJsonObject& arguments) {
  if (!channel_ || !channel_->connected()) return -1;
  const int id = nextCommand_++;
  channel_->send(session::commandMessage(id, command, arguments));
  return id;
}

void SessionSupervisor::setState(State s) {
  if (s == state_) return;
  state_ = s;
  emit stateChanged(s);
}

void SessionSupervisor::onConnection() {
  while (QLocalSocket* socket = server_->nextPendingConnection()) {
    if (channel_) {  // one session per supervisor
      socket->abort();
      socket->deleteLater();
      continue;
    }
    channel_ = new session::ControlChannel(socket, this);
    connect(channel_, &session::ControlChannel::messageReceived, this, &SessionSupervisor::onMessage);
    connect(channel_, &session::ControlChannel::protocolError, this, [this](const QString& why) {
      log(tr("The session does not speak the protocol: %1").arg(why));
    });
  }
}

void SessionSupervisor::onMessage(const QJsonObject& m) {
  sinceMessage_.restart();
  const QString type = m.value("type").toString();
  if (type == "hello") {
    const int version = m.value("protocol").toInt();
    if (version != session::kProtocolVersion) {
      channel_->send(session::errorMessage(tr("protocol %1 is not supported; this workstation speaks %2")
                                               .arg(version).arg(session::kProtocolVersion)));
      log(tr("The session speaks protocol %1, this workstation %2: stopping it.").arg(version).arg(session::kProtocolVersion));
      process_->terminate();
      return;
    }
    channel_->send(session::welcomeMessage());
    log(tr("Session connected (pid %1, version %2).").arg(m.value("pid").toInteger()).arg(m.value("software_version").toString()));
  } else if (type == "heartbeat") {
    heard_ = true;
    if (state_ == State::Starting) setState(State::Running);
    if (state_ == State::Hung) {
      log(tr("The session responds again."));
      setState(State::Running);
    }
    status_.frameHz = m.value("frame_hz").toDouble();
    status_.frames = m.value("frames").toInt();
    status_.hapticHz = m.value("haptic_hz").toDouble();
    status_.worstTickUs = m.value("worst_tick_us").toDouble();
    status_.drillOn = m.value("drill_on").toBool();
    status_.recording = m.value("recording").toBool();
    status_.recordingBytes = m.value("recording_bytes").toInteger();
    const QStringList files = m.value("recording_files").toVariant().toStringList();
    if (!files.isEmpty() || status_.recording) status_.recordingFiles = files;
    status_.burr = m.value("burr").toString();
    status_.warning = m.value("warning").toString();
    status_.status = m.value("status").toString();
    status_.sessionTimeS = m.value("time_s").toDouble();
    status_.nearestStructure = m.value("nearest_structure").toString();
    status_.nearestMm = m.value("nearest_mm").toDouble(-1);
    const QJsonObject instructor = m.value("instructor").toObject();
    status_.paused = instructor.value("paused").toBool();
    status_.instructorMessage = instructor.value("instructor_message").toString();
    const QJsonObject mirror = instructor.value("mirror").toObject();
    status_.mirrorOn = mirror.value("on").toBool();
    status_.mirrorFrames = mirror.value("frames").toInteger();
    status_.mirrorHz = mirror.value("hz").toDouble();
    const QJsonObject eyes = m.value("eye_tracker").toObject();
    status_.eyeState = eyes.value("state").toString();
    status_.eyeMessage = eyes.value("message").toString();
    status_.eyeSamples = eyes.value("gaze_samples").toInteger();
    status_.calibrating = eyes.value("calibrating").toBool();
    if (eyes.contains("validation_deg")) status_.validationDeg = eyes.value("validation_deg").toDouble();
    emit statusUpdated();
  } else if (type == "reply") {
    emit commandReplied(m.value("id").toInt(), m.value("ok").toBool(), m.value("message").toString());
  } else if (type == "mirror_frame") {
    if (m.value("key").toString() == mirrorKey_) readMirrorFrame();  // not a frame of an earlier mirror
  } else if (type == "log") {
    log(m.value("text").toString());
  } else if (type == "bye") {
    const QStringList files = m.value("files").toVariant().toStringList();
    if (!files.isEmpty()) status_.recordingFiles = files;
  }
}

void SessionSupervisor::watchdog() {
  if (!process_ || process_->state() == QProcess::NotRunning) return;
  // Ending: the session closes its recording without heartbeats; the kill timer bounds it.
  if (state_ == State::Stopping) return;
  const bool startingUp = !heard_ && state_ == State::Starting;
  const qint64 silent = sinceMessage_.elapsed();
  if (startingUp) {
    if (sinceStart_.elapsed() < startupTimeoutMs_) return;
    log(tr("The session sent nothing for %1 s after starting: killing it.").arg(startupTimeoutMs_ / 1000));
    killHung();
    return;
  }
  if (silent < session::kHungAfterMs) return;
  // Said at once (the HMD image is frozen: the trainee must know), killed only if it stays so: a
  // frame that took long on a slow GPU recovers by itself, a deadlock does not.
  if (state_ != State::Hung) {
    log(tr("The session has not answered for %1 s: not responding (killed if it stays so for %2 s; Stop kills it now).")
            .arg(silent / 1000.0, 0, 'f', 1).arg(killHungAfterMs_ / 1000.0, 0, 'f', 0));
    setState(State::Hung);
  }
  if (silent >= killHungAfterMs_) {
    log(tr("Still not responding after %1 s: killing the session.").arg(silent / 1000.0, 0, 'f', 1));
    killHung();
  }
}

void SessionSupervisor::killHung() {
  watchdog_.stop();
  killTimer_.stop();
  killed_ = true;
  // A hung event loop cannot end itself: SIGKILL. The recorder flushed every half second.
  process_->kill();
}

void SessionSupervisor::onFinished(int exitCode, QProcess::ExitStatus exitStatus) {
  watchdog_.stop();
  killTimer_.stop();
  mirror_.reset();  // the session's segment goes with it
  if (channel_) {
    channel_->deleteLater();
    channel_ = nullptr;
  }
  if (killed_) {
    setState(State::Killed);
  } else if (exitStatus == QProcess::CrashExit && state_ != State::Stopping) {
    log(tr("The session crashed (%1).").arg(process_->errorString()));
    setState(State::Crashed);
  } else if (exitCode != 0 && state_ != State::Stopping) {
    log(tr("The session ended with an error (exit code %1).").arg(exitCode));
    setState(heard_ ? State::Crashed : State::FailedToStart);
  } else {
    log(tr("The session ended."));
    setState(State::Ended);
  }
  checkRecording();
}

void SessionSupervisor::checkRecording() {
  const QStringList files = status_.recordingFiles;
  if (files.isEmpty()) return;
  int readable = 0;
  QStringList problems;
  // The first open of a killed writer's file fails by design (then SWMR read succeeds): keep
  // HDF5's error stack out of the terminal; failures are reported below.
  H5::Exception::dontPrint();
  for (const QString& f : files) {
    try {
      bool interrupted = false;
      recording::openRecordingFile(f.toStdString(), &interrupted);
      recording::readRecordingMetadata(f.toStdString());
      ++readable;
      if (interrupted) problems << tr("%1 was being written (kept up to its last flush)").arg(QFileInfo(f).fileName());
    } catch (const std::exception& e) {
      problems << tr("%1: %2").arg(QFileInfo(f).fileName(), QString::fromUtf8(e.what()));
    }
  }
  const QString summary = tr("Recording: %1 of %2 file(s) readable%3")
                              .arg(readable).arg(files.size())
                              .arg(problems.isEmpty() ? QString() : "; " + problems.join("; "));
  log(summary);
  emit recordingChecked(readable, int(files.size()), summary);
}

void SessionSupervisor::log(const QString& line) { emit logged(line); }

bool SessionSupervisor::startMirror(double maxHz, int maxWidth) {
  if (!channel_) return false;
  static std::atomic<int> counter{0};
  mirrorKey_ = QStringLiteral("fivrs-mirror-%1-%2").arg(QCoreApplication::applicationPid()).arg(++counter);
  mirror_ = std::make_unique<session::MirrorReader>();
  return sendCommand(session::command::kMirror, {{"on", true}, {"key", mirrorKey_}, {"max_hz", maxHz}, {"max_width", maxWidth}}) >= 0;
}

void SessionSupervisor::stopMirror() {
  if (channel_) sendCommand(session::command::kMirror, {{"on", false}});
  mirror_.reset();
}

int SessionSupervisor::sendMessage(const QString& text, double seconds) {
  return sendCommand(session::command::kMessage, {{"text", text}, {"seconds", seconds}});
}

int SessionSupervisor::setPaused(bool paused) { return sendCommand(session::command::kPause, {{"on", paused}}); }

// The session created the segment before it announced the first frame: attach then, once.
void SessionSupervisor::readMirrorFrame() {
  if (!mirror_) return;  // stopped here, frames still in flight
  if (!mirror_->attached()) {
    QString error;
    if (!mirror_->attach(mirrorKey_, &error)) {
      log(error);
      return;  // tried again at the next frame
    }
  }
  session::MirrorImage image;
  if (!mirror_->read(&image)) return;
  const QImage frame(reinterpret_cast<const uchar*>(image.rgb.constData()), image.width, image.height, image.width * 3,
                     QImage::Format_RGB888);
  emit mirrorFrame(frame.copy(), qint64(image.seq), QDateTime::currentMSecsSinceEpoch() - image.wallMs);
}

}  // namespace fivrs
