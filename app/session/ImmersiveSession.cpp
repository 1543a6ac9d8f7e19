#include "ImmersiveSession.h"

#include "InstructorLink.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QImage>
#include <QJsonArray>
#include <QLocalSocket>
#include <QWidget>
#include <iostream>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "app/drilling/CameraFrame.h"
#include "app/drilling/DrillDevices.h"
#include "app/drilling/DrillSession.h"
#include "app/drilling/DrillSoundPlayer.h"
#include "ControlChannel.h"
#include "EyeTrackingSession.h"
#include "SessionHud.h"
#include "SessionOutput.h"
#include "model/Document.h"
#include "devices/DeviceMonitor.h"
#include "devices/HapticDevice.h"
#include "devices/InputMixer.h"
#include "devices/KeyboardMouseDevice.h"
#include "io/DataSource.h"
#include "widgets/View3DWidget.h"
#include "vtk_ext/RecordingCameras.h"
#include "widgets/VtkBridgeWidget.h"

namespace fivrs::session {

ImmersiveSession::ImmersiveSession(SessionOptions options, QObject* parent)
    : QObject(parent), options_(std::move(options)), document_(std::make_unique<Document>()) {
  clock_.start();
  // HMDs refresh at 90 Hz; the frame loop asks for no more (a desktop compositor may give less).
  frameTimer_.setInterval(11);
  connect(&frameTimer_, &QTimer::timeout, this, [this] { if (output_) output_->view()->render(); });
  heartbeatTimer_.setInterval(kHeartbeatIntervalMs);
  connect(&heartbeatTimer_, &QTimer::timeout, this, &ImmersiveSession::sendHeartbeat);
  durationTimer_.setSingleShot(true);
  connect(&durationTimer_, &QTimer::timeout, this, [this] { finish(0); });
}

ImmersiveSession::~ImmersiveSession() {
  // Children that point into the output and the document go first (QObject would delete them
  // after the members they use).
  delete eyes_;
  if (drill_) drill_->stop();
  delete drill_;
  hud_.reset();
  output_.reset();
}

View3DWidget* ImmersiveSession::view() const { return output_ ? output_->view() : nullptr; }

bool ImmersiveSession::start(QString* error) {
  if (!connectControl(error) || !loadAnatomy(error)) return false;
  output_ = SessionOutput::open(options_, error);
  if (!output_) return false;
  output_->view()->setDataset(document_->activeDataset());
  output_->onCameraReset();  // setDataset placed the camera
  if (!output_->note().isEmpty()) log(output_->note());
  connect(document_.get(), &Document::voxelsChanged, output_->view(), &View3DWidget::updateVoxels);
  connect(output_->view(), &View3DWidget::frameRendered, this, &ImmersiveSession::onFrame);
  connect(output_.get(), &SessionOutput::closed, this, [this] { finish(0); });
  hud_ = std::make_unique<SessionHud>(output_->view()->renderer(), output_->hudScale(), output_->hudInset());
  if (!startDrilling(error)) return false;
  if (!options_.eyeTracker.isEmpty()) {
    eyes_ = new EyeTrackingSession(drill_, output_->view()->renderer(), this);
    connect(eyes_, &EyeTrackingSession::logged, this, &ImmersiveSession::log);
    QString why;
    if (!eyes_->start(options_.eyeTracker, &why)) {
      if (error) *error = tr("--eye-tracker %1: %2").arg(options_.eyeTracker, why);
      return false;
    }
  }
  startCameras();
  updateHud();
  frameClock_.start();
  frameTimer_.start();
  heartbeatTimer_.start();
  if (options_.durationS > 0) durationTimer_.start(int(options_.durationS * 1000));
  sendHeartbeat();
  return true;
}

bool ImmersiveSession::connectControl(QString* error) {
  if (options_.controlSocket.isEmpty()) return true;
  auto* socket = new QLocalSocket;
  socket->connectToServer(options_.controlSocket);
  if (!socket->waitForConnected(3000)) {
    if (error)
      *error = QString("cannot reach the workstation at control socket '%1' (%2): start the session from the "
                       "workstation's Session dock, or leave out --control")
                   .arg(options_.controlSocket, socket->errorString());
    delete socket;
    return false;
  }
  control_ = new ControlChannel(socket, this);
  connect(control_, &ControlChannel::messageReceived, this, &ImmersiveSession::onMessage);
  connect(control_, &ControlChannel::protocolError, this, [this](const QString& why) {
    log(tr("Supervision connection closed: %1").arg(why));
  });
  // The workstation went away: the trainee's session and its recording go on; it can be ended here.
  connect(control_, &ControlChannel::disconnected, this, [this] {
    if (!finishing_) log(tr("The workstation disconnected; the session goes on (close the window to end it)."));
  });
  control_->send(helloMessage(QCoreApplication::applicationPid(), QCoreApplication::applicationVersion()));
  return true;
}

bool ImmersiveSession::loadAnatomy(QString* error) {
  const LoadResult result = loadDataSource(options_.anatomy.toStdString());
  if (!result.ok()) {
    if (error) *error = QString::fromStdString(result.error);
    return false;
  }
  for (const auto& d : result.datasets) {
    if (!d->segmentation) continue;
    document_->setActiveIndex(document_->addDataset(d));
    log(tr("Anatomy: %1").arg(QString::fromStdString(d->name)));
    return true;
  }
  if (error)
    *error = QString("'%1' has no segmentation to drill: open a .seg.nrrd, an ADF volume or a segmented scan "
                     "(a plain CT can be drilled once it is segmented)").arg(options_.anatomy);
  return false;
}

bool ImmersiveSession::startDrilling(QString* error) {
  if (!drill_) {
    drill_ = new DrillSession(document_.get(), this);
    drill_->mixer()->setBurrSizes(options_.burrSizesMm);
    devices_ = new DrillDevices(drill_, output_->view()->bridge(), this);
    sound_ = new DrillSoundPlayer({}, this);
    drill_->setSound(sound_);
    log(sound_->available() ? tr("Drill sound on %1").arg(sound_->deviceName())
                            : tr("No drill sound: %1 (the session runs without it)").arg(sound_->unavailableReason()));
    connect(sound_, &DrillSoundPlayer::availabilityChanged, this, [this](bool, const QString& why) {
      log(tr("Drill sound stopped: %1 (the session goes on)").arg(why));
    });
    connect(devices_, &DrillDevices::deviceConnected, this,
            [this](devices::InputDevice* d) { log(tr("Device connected: %1").arg(d->displayName())); });
    connect(drill_, &DrillSession::stateUpdated, this, &ImmersiveSession::onState);
    connect(drill_, &DrillSession::eventLogged, this, &ImmersiveSession::log);
    connect(drill_, &DrillSession::recordingError, this, [this](const QString& m) { status_ = m; });
    connect(drill_->mixer(), &devices::InputMixer::commandDeviceLost, this, [this](const QString& m) {
      status_ = tr("Drill stopped: %1").arg(m);
    });
    instructor_ = new InstructorLink(
        drill_, [this](const QJsonObject& m) { if (control_) control_->send(m); },
        [this] { return drill_->sessionClock()(); }, this);
  }
  drill_->setRecording(options_.recordFolder, options_.participant);
  drill_->setRecordGaze(!options_.eyeTracker.isEmpty());
  // /metadata_v3's camera: the head camera's view angle (the recording cameras render with its
  // projection), and the stereo base when the recording cameras' pair is recorded.
  const RecordingCameraOptions cameras;
  recording::RecordingCameraModel model;
  double fov = model.verticalViewAngleDeg, aspect = 1;
  output_->viewFrustum(&fov, &aspect);
  model.verticalViewAngleDeg = fov;
  if (options_.camerasHz > 0) {
    drill_->setRecordCameras(cameras.width, cameras.height, options_.cameraCompression);
    model.stereoBaselineMm = cameras.stereo ? cameras.baselineMm : 0.0;
  }
  drill_->setRecordingCamera(model);
  QString why;
  if (!drill_->start(&why)) {
    if (error) *error = why;
    return false;
  }
  drill_->setBurr(options_.burr);
  instructor_->applyPause();  // a pause holds across a new trial
  if (drill_->recording()) recordingClock_.start();
  output_->view()->bridge()->setFocus();
  return true;
}

void ImmersiveSession::startCameras() {
  if (options_.camerasHz <= 0) return;
  cameras_ = std::make_unique<RecordingCameras>();
  cameras_->setDataset(document_->activeDataset());
  cameras_->setSettings(output_->view()->renderSettings().get());
  connect(document_.get(), &Document::voxelsChanged, this, [this](const VoxelBox& box) { cameras_->updateVoxels(box); });
  cameraTimer_.setInterval(int(1000.0 / options_.camerasHz));
  connect(&cameraTimer_, &QTimer::timeout, this, &ImmersiveSession::captureCameras);
  cameraTimer_.start();
  log(tr("Recording the cameras (stereo pair, segmentation, depth; %1x%2) at %3 Hz")
          .arg(cameras_->options().width).arg(cameras_->options().height).arg(options_.camerasHz));
}

void ImmersiveSession::captureCameras() {
  if (!cameras_ || !drill_->recording()) return;
  // Rendered here on the GUI thread (GL), written by the recorder thread: the haptic loop never
  // waits for either.
  CameraFrame frame = cameras_->capture(output_->view()->renderer()->GetActiveCamera(), drill_->sessionClock()());
  drill_->recordCameraFrame(std::move(frame));
}

void ImmersiveSession::pollEyeTracker() {
  if (!eyes_ || !output_) return;
  double fov = 30, aspect = 1;
  output_->viewFrustum(&fov, &aspect);
  eyes_->poll(fov, aspect);
}

void ImmersiveSession::onFrame() {
  ++frames_;
  // First, while the frame is in the framebuffer and its context current.
  if (instructor_) instructor_->onFrame(output_->view());
  pollEyeTracker();
  // What the trainee saw from where: the head camera, every presented frame.
  if (drill_ && drill_->recording()) {
    vtkCamera* c = output_->view()->renderer()->GetActiveCamera();
    sim::Pose pose;
    pose.position = {c->GetPosition()[0], c->GetPosition()[1], c->GetPosition()[2]};
    pose.rotation = cameraFrame(c);
    drill_->recordCameraPose(drill_->sessionClock()(), pose);
  }
  if (frameClock_.elapsed() >= 500) {
    frameHz_ = (frames_ - framesAtLastRate_) * 1000.0 / double(frameClock_.restart());
    framesAtLastRate_ = frames_;
  }
  if (options_.frames > 0 && frames_ >= options_.frames) QTimer::singleShot(0, this, [this] { finish(0); });
}

void ImmersiveSession::onState() {
  showDrillIn(output_->view(), drill_);
  if (cameras_) showDrillIn(cameras_.get(), drill_);
  updateHud();
}

void ImmersiveSession::updateHud() {
  if (!hud_ || !drill_) return;
  const sim::DrillState& s = drill_->state();
  HudState h;
  h.burr = QString::fromStdString(sim::burrLabel(drill_->active() ? s.burrSpec : options_.burr));
  h.speed = s.drillOn ? s.speed : drill_->mixer()->defaultSpeed();
  h.drillOn = s.drillOn;
  h.recording = drill_->recording();
  h.recordingS = h.recording ? recordingClock_.elapsed() / 1000.0 : 0.0;
  h.warning = drill_->warningText();
  h.nearest = nearestStructure();
  h.nearestMm = s.nearestCriticalMm;
  const QString eyes = eyes_ ? eyes_->hudText() : QString();
  h.status = eyes.isEmpty() ? status_ : eyes;
  // Said once on the HUD for the whole session: no warning will ever come.
  if (h.status.isEmpty() && drill_->active() && !drill_->knowsCriticalStructures())
    h.status = tr("No critical structures known: no warnings");
  if (instructor_) instructor_->decorate(h);
  hud_->update(h);
}

void ImmersiveSession::onMessage(const QJsonObject& message) {
  const QString type = message.value("type").toString();
  if (type == "welcome") {
    welcomed_ = true;
  } else if (type == "error") {
    log(tr("The workstation refused the connection: %1").arg(message.value("message").toString()));
    control_->close();
  } else if (type == "command") {
    handleCommand(message);
  }
}

void ImmersiveSession::handleCommand(const QJsonObject& c) {
  const int id = c.value("id").toInt();
  const QString command = c.value("command").toString();
  auto reply = [&](bool ok, const QString& text) {
    if (control_) control_->send(replyMessage(id, ok, text));
    log(text);
  };
  bool ok = false;
  QString text;
  if (instructor_ && instructor_->handle(command, c, &ok, &text)) {
    reply(ok, text);
    updateHud();
  } else if (command == command::kStop) {
    reply(true, tr("Ending the session."));
    QTimer::singleShot(0, this, [this] { finish(0); });
  } else if (command == command::kMute) {
    const bool on = c.value("on").toBool(true);
    sound_->setMuted(on);
    const QString state = on ? tr("Drill sound muted.") : tr("Drill sound on.");
    reply(true, sound_->available() ? state : state + " " + tr("(No audio output here: %1.)").arg(sound_->unavailableReason()));
  } else if (command == command::kReset) {
    drill_->resetAnatomy();
    reply(true, tr("Anatomy reset."));
  } else if (command == command::kUndo) {
    drill_->undoStroke();
    reply(true, tr("Last stroke undone."));
  } else if (command == command::kBurr) {
    sim::Burr b;
    b.diameterMm = c.value("burr_mm").toDouble();
    const auto type = sim::parseBurrType(c.value("burr_type").toString("cutting").toStdString());
    if (!type || !options_.allowsBurrSize(b.diameterMm)) return reply(false, tr("No such burr in this session's set: %1 mm %2")
                                                 .arg(b.diameterMm).arg(c.value("burr_type").toString()));
    b.type = *type;
    drill_->setBurr(b);
    reply(true, tr("Burr: %1").arg(QString::fromStdString(sim::burrLabel(b))));
  } else if (command == command::kStopRecording) {
    if (!drill_->recording()) return reply(true, tr("Not recording."));
    drill_->stopRecording();
    options_.recordFolder.clear();
    reply(true, tr("Recording closed: %1").arg(drill_->recordedFiles().join(", ")));
  } else if (command == command::kStartRecording) {
    if (drill_->recording()) return reply(true, tr("Already recording."));
    const QString folder = c.value("folder").toString(options_.recordFolder);
    if (folder.isEmpty()) return reply(false, tr("start_recording needs a folder"));
    options_.recordFolder = folder;
    if (c.contains("participant")) options_.participant = c.value("participant").toString();
    // A recording starts on the intact anatomy (its replay must be exact): a new trial.
    drill_->stop();
    document_->activeDataset()->occupancy.reset();
    QString error;
    if (!startDrilling(&error)) return reply(false, tr("Could not start the recorded trial: %1").arg(error));
    if (eyes_) eyes_->restart();  // the new trial's clock starts at 0: sync the tracker again
    reply(true, tr("New recorded trial on the intact anatomy, recording to %1").arg(folder));
  } else if (command == command::kCalibrate) {
    if (!eyes_) return reply(false, tr("This session has no eye tracker (--eye-tracker)."));
    eyes_->calibrate();
    reply(true, tr("Eye-tracker calibration started."));
  } else {
    reply(false, tr("Unknown command '%1' (protocol %2)").arg(command).arg(kProtocolVersion));
  }
}

void ImmersiveSession::sendHeartbeat() {
  updateHud();
  if (!control_ || !control_->connected() || !drill_) return;
  const sim::DrillState& s = drill_->state();
  QJsonArray files;
  for (const QString& f : drill_->recordedFiles()) files.append(f);
  control_->send({{"type", "heartbeat"},
                  {"seq", ++heartbeatSeq_},
                  {"time_s", clock_.elapsed() / 1000.0},
                  {"frame_hz", frameHz_},
                  {"frames", frames_},
                  {"haptic_hz", drill_->tickRateHz()},
                  {"worst_tick_us", drill_->worstTickMicros()},
                  {"drill_on", s.drillOn},
                  {"burr", QString::fromStdString(sim::burrLabel(s.burrSpec))},
                  {"recording", drill_->recording()},
                  {"recording_bytes", drill_->recordingBytes()},
                  {"recording_files", files},
                  {"warning", drill_->warningText()},
                  {"nearest_structure", nearestStructure()},
                  {"nearest_mm", s.nearestCriticalMm < 1e8 ? s.nearestCriticalMm : -1.0},
                  {"status", status_},
                  {"instructor", instructor_ ? instructor_->status() : QJsonObject{}},
                  {"sound", QJsonObject{{"available", sound_ && sound_->available()},
                                        {"muted", sound_ && sound_->muted()},
                                        {"reason", sound_ ? sound_->unavailableReason() : QString()}}},
                  {"eye_tracker", eyeTrackerJson()}});
}

QString ImmersiveSession::nearestStructure() const {
  const sim::DrillState& s = drill_->state();
  if (!drill_->active() || s.nearestCriticalSegment < 0 || s.nearestCriticalMm >= 1e8) return {};
  return drill_->segmentName(s.nearestCriticalSegment);
}

QJsonObject ImmersiveSession::eyeTrackerJson() const {
  if (!eyes_) return {};
  const eyetracking::TrackerStatus s = eyes_->status();
  QJsonObject o{{"state", eyetracking::trackerStateName(s.state)},
                {"message", QString::fromStdString(s.message)},
                {"gaze_samples", qint64(s.gazeSamples)},
                {"calibrating", eyes_->calibrating()},
                {"tracker_calibration", eyetracking::calibrationStateName(s.calibration.state)}};
  if (s.calibration.state == eyetracking::CalibrationState::Failed)
    o.insert("calibration_message", QString::fromStdString(s.calibration.message));
  if (eyes_->calibrationResultKnown()) o.insert("validation_deg", eyes_->calibrationResult().meanErrorDeg);
  return o;
}

void ImmersiveSession::log(const QString& text) {
  std::cerr << "fivrs-session: " << text.toStdString() << std::endl;
  if (control_ && control_->connected()) control_->send(logMessage(text));
  emit logged(text);
}

void ImmersiveSession::finish(int exitCode) {
  if (finishing_) return;
  finishing_ = true;
  frameTimer_.stop();
  cameraTimer_.stop();
  heartbeatTimer_.stop();
  durationTimer_.stop();
  if (output_ && !options_.screenshot.isEmpty()) {
    const QImage frame = output_->grabFrame();
    if (frame.isNull() || !frame.save(options_.screenshot)) {
      log(tr("Cannot write the screenshot '%1': check the folder exists and is writable.").arg(options_.screenshot));
      exitCode = exitCode ? exitCode : 2;
    }
  }
  QStringList files;
  if (eyes_) {
    pollEyeTracker();  // the last samples into the recording
    eyes_->stop();
  }
  if (drill_) {
    drill_->stop();  // closes the recording
    files = drill_->recordedFiles();
  }
  if (control_ && control_->connected()) {
    control_->send({{"type", "bye"}, {"files", QJsonArray::fromStringList(files)}});
    control_->close();
  }
  emit finished(exitCode);
}

}  // namespace fivrs::session
