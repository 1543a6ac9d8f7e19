#include "SessionDock.h"

#include "CriticalDistanceLabel.h"
#include "InstructorPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScreen>
#include <QStandardPaths>
#include <QVBoxLayout>
#include <cmath>

#include "SessionSupervisor.h"
#include "app/session/ControlProtocol.h"
#include "model/Document.h"
#include "io/DatasetWriter.h"
#include "sim/streams/Burr.h"

namespace fivrs {

namespace {
constexpr const char* kChooseProfile = "Choose a profile file...";

QString sizeText(qint64 bytes) {
  return bytes >= (1 << 20) ? QString("%1 MB").arg(bytes / 1048576.0, 0, 'f', 1) : QString("%1 kB").arg(bytes / 1024);
}
}  // namespace

SessionDock::SessionDock(Document* document, SessionSupervisor* supervisor, QWidget* parent)
    : QWidget(parent), document_(document), supervisor_(supervisor) {
  auto* form = new QFormLayout;
  participant_ = new QLineEdit;
  participant_->setPlaceholderText(tr("pseudonym, e.g. p01 (never a name)"));
  form->addRow(tr("Participant"), participant_);
  anatomy_ = new QComboBox;
  form->addRow(tr("Anatomy"), anatomy_);
  auto* burrRow = new QHBoxLayout;
  for (std::size_t i = 0; i < sim::kBurrDiametersMm.size(); ++i) {
    burrs_[i] = new QCheckBox(QString("%1 mm").arg(sim::kBurrDiametersMm[i]));
    burrs_[i]->setChecked(true);
    burrRow->addWidget(burrs_[i]);
  }
  form->addRow(tr("Burr set"), burrRow);
  startBurr_ = new QComboBox;
  for (double d : sim::kBurrDiametersMm)
    for (const char* type : {"cutting", "diamond"}) startBurr_->addItem(QString("%1 mm %2").arg(d).arg(type), QString("%1:%2").arg(d).arg(type));
  startBurr_->setCurrentIndex(4);  // 4 mm cutting
  startBurr_->setToolTip(tr("The burr mounted at the start; while the session runs, choosing one mounts it"));
  form->addRow(tr("Burr"), startBurr_);
  output_ = new QComboBox;
  output_->addItem(tr("Desktop window"), "window");
  output_->addItem(tr("Head-mounted display"), "hmd");
  form->addRow(tr("Output"), output_);
  screen_ = new QComboBox;
  form->addRow(tr("Screen"), screen_);
  profile_ = new QComboBox;
  profile_->addItem(tr("Vive Pro (FIVRS lens model)"), "vive-pro");
  profile_->addItem(tr(kChooseProfile), QString());
  form->addRow(tr("Headset"), profile_);
  auto* recordRow = new QHBoxLayout;
  record_ = new QCheckBox(tr("Record to"));
  record_->setChecked(true);
  folder_ = new QLineEdit(QDir(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation)).filePath("FIVRS recordings"));
  auto* browse = new QPushButton(tr("..."));
  recordRow->addWidget(record_);
  recordRow->addWidget(folder_, 1);
  recordRow->addWidget(browse);
  form->addRow(tr("Recording"), recordRow);
  cameras_ = new QCheckBox(tr("Record the cameras at 10 Hz (stereo pair, segmentation, depth)"));
  cameras_->setToolTip(tr("Rendered offscreen into the recording's vision_data: costs frame rate on a slow GPU"));
  form->addRow(QString(), cameras_);
  cameraCompression_ = new QComboBox;
  const auto codecName = [](recording::CameraCompression c) {
    return QString::fromStdString(recording::compressionName(c));
  };
  cameraCompression_->addItem(tr("LZ4: least CPU (readers need HDF5's LZ4 filter)"),
                              codecName(recording::CameraCompression::Lz4));
  cameraCompression_->addItem(tr("Deflate: any HDF5 reader, ~3.5x the CPU"),
                              codecName(recording::CameraCompression::Deflate));
  cameraCompression_->setCurrentIndex(cameraCompression_->findData(codecName(recording::kDefaultCameraCompression)));
  cameraCompression_->setEnabled(false);
  form->addRow(tr("Camera frames"), cameraCompression_);
  connect(record_, &QCheckBox::toggled, cameras_, &QCheckBox::setEnabled);
  auto cameraChoices = [this] { cameraCompression_->setEnabled(record_->isChecked() && cameras_->isChecked()); };
  connect(record_, &QCheckBox::toggled, this, cameraChoices);
  connect(cameras_, &QCheckBox::toggled, this, cameraChoices);
  eyeTracker_ = new QLineEdit;
  eyeTracker_->setPlaceholderText(tr("none, or pupil://127.0.0.1:50020"));
  form->addRow(tr("Eye tracker"), eyeTracker_);
  mute_ = new QCheckBox(tr("Mute drill sound"));
  mute_->setToolTip(tr("The drill sound and the critical-structure cue in the session (also while it runs)"));
  form->addRow(mute_);

  start_ = new QPushButton(tr("Start session"));
  stop_ = new QPushButton(tr("Stop"));
  recordToggle_ = new QPushButton(tr("Stop recording"));
  reset_ = new QPushButton(tr("Reset anatomy"));
  calibrate_ = new QPushButton(tr("Calibrate eyes"));
  calibrate_->setToolTip(tr("Run the 9-target eye-tracker calibration and validation in the session"));
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {start_, stop_, recordToggle_, reset_, calibrate_}) buttons->addWidget(b);
  state_ = new QLabel(SessionSupervisor::stateText(supervisor_->state()));
  state_->setStyleSheet("font-weight: bold");
  live_ = new QLabel;
  live_->setWordWrap(true);
  eyes_ = new QLabel;
  eyes_->setWordWrap(true);
  warning_ = new QLabel;
  warning_->setStyleSheet("color: #c62828; font-weight: bold");
  nearest_ = new QLabel;
  log_ = new QPlainTextEdit;
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(2000);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(state_);
  layout->addWidget(live_);
  layout->addWidget(eyes_);
  layout->addWidget(nearest_);
  layout->addWidget(warning_);
  layout->addWidget(instructor_ = new InstructorPanel(supervisor_, this), 1);
  layout->addWidget(log_, 1);

  connect(browse, &QPushButton::clicked, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Recording folder"), folder_->text());
    if (!d.isEmpty()) folder_->setText(d);
  });
  connect(profile_, &QComboBox::activated, this, [this](int index) {
    if (profile_->itemText(index) == tr(kChooseProfile)) chooseProfile();
  });
  connect(start_, &QPushButton::clicked, this, &SessionDock::onStart);
  connect(stop_, &QPushButton::clicked, this, [this] { supervisor_->stop(); });
  connect(reset_, &QPushButton::clicked, this, [this] { supervisor_->sendCommand(session::command::kReset); });
  // During a session the burr box changes the mounted burr (sizes of the session's set only).
  connect(startBurr_, &QComboBox::activated, this, [this] {
    if (!supervisor_->running()) return;
    const QStringList b = startBurr_->currentData().toString().split(':');
    supervisor_->sendCommand(session::command::kBurr, {{"burr_mm", b[0].toDouble()}, {"burr_type", b[1]}});
  });
  connect(calibrate_, &QPushButton::clicked, this, [this] { supervisor_->sendCommand(session::command::kCalibrate); });
  connect(mute_, &QCheckBox::toggled, this, [this](bool on) {
    if (supervisor_->running()) supervisor_->sendCommand(session::command::kMute, {{"on", on}});
  });
  connect(recordToggle_, &QPushButton::clicked, this, [this] {
    if (supervisor_->status().recording) supervisor_->sendCommand(session::command::kStopRecording);
    else supervisor_->sendCommand(session::command::kStartRecording,
                                  {{"folder", folder_->text()}, {"participant", participant_->text().trimmed()}});
  });
  connect(supervisor_, &SessionSupervisor::stateChanged, this, &SessionDock::onStateChanged);
  connect(supervisor_, &SessionSupervisor::statusUpdated, this, &SessionDock::onStatus);
  connect(supervisor_, &SessionSupervisor::logged, this, &SessionDock::appendLog);
  connect(supervisor_, &SessionSupervisor::commandReplied, this, [this](int, bool ok, const QString& m) {
    appendLog((ok ? "" : tr("refused: ")) + m);
  });
  connect(document_, &Document::datasetsChanged, this, &SessionDock::refreshDatasets);
  connect(qApp, &QGuiApplication::screenAdded, this, &SessionDock::refreshScreens);
  connect(qApp, &QGuiApplication::screenRemoved, this, &SessionDock::refreshScreens);
  refreshDatasets();
  refreshScreens();
  onStateChanged();
}

void SessionDock::refreshDatasets() {
  const QString current = anatomy_->currentText();
  anatomy_->clear();
  for (int i = 0; i < document_->datasetCount(); ++i) {
    const auto d = document_->dataset(i);
    if (d && d->segmentation) anatomy_->addItem(QString::fromStdString(d->name), i);
  }
  if (anatomy_->count() == 0) anatomy_->addItem(tr("(open a segmented anatomy first)"), -1);
  const int again = anatomy_->findText(current);
  anatomy_->setCurrentIndex(again >= 0 ? again : std::max(0, anatomy_->findData(document_->activeIndex())));
}

void SessionDock::refreshScreens() {
  screen_->clear();
  const QList<QScreen*> screens = QGuiApplication::screens();
  for (int i = 0; i < screens.size(); ++i) {
    const QRect g = screens[i]->geometry();
    screen_->addItem(QString("%1: %2 (%3x%4)").arg(i).arg(screens[i]->name()).arg(g.width()).arg(g.height()), i);
  }
}

void SessionDock::chooseProfile() {
  const QString f = QFileDialog::getOpenFileName(this, tr("Headset profile"), QString(), tr("Headset profile (*.json)"));
  if (f.isEmpty()) {
    profile_->setCurrentIndex(0);
    return;
  }
  profile_->insertItem(profile_->count() - 1, QFileInfo(f).fileName(), f);
  profile_->setCurrentIndex(profile_->count() - 2);
}

std::optional<session::SessionOptions> SessionDock::options(QString* error) const {
  auto fail = [&](const QString& m) -> std::optional<session::SessionOptions> {
    if (error) *error = m;
    return std::nullopt;
  };
  session::SessionOptions o;
  const int index = anatomy_->currentData().toInt();
  const std::shared_ptr<Dataset> d = index >= 0 ? document_->dataset(index) : nullptr;
  if (!d || !d->segmentation) return fail(tr("Open a segmented anatomy first (File > Open, or the demo)."));
  // The session loads the anatomy itself. One file (or the demo) is passed as it is; anything
  // else (a scan with a segmentation attached, an edited table) is written out first.
  if (!d->sourcePath.empty() && (d->format == "demo" || d->format == "seg.nrrd" || d->format == "adf-png")) {
    o.anatomy = QString::fromStdString(d->sourcePath);
  } else {
    const QString file = QDir::temp().filePath(QString("fivrs-session-anatomy-%1.seg.nrrd").arg(QCoreApplication::applicationPid()));
    std::string why;
    if (!writeDataset(*d, file.toStdString(), &why)) return fail(tr("Cannot hand the anatomy to the session: %1").arg(QString::fromStdString(why)));
    o.anatomy = file;
  }
  o.participant = participant_->text().trimmed();
  if (o.participant.isEmpty()) return fail(tr("Enter the participant's pseudonym (e.g. p01)."));
  o.burrSizesMm.clear();
  for (std::size_t i = 0; i < sim::kBurrDiametersMm.size(); ++i)
    if (burrs_[i]->isChecked()) o.burrSizesMm.push_back(sim::kBurrDiametersMm[i]);
  if (o.burrSizesMm.empty()) return fail(tr("Pick at least one burr size."));
  const QStringList first = startBurr_->currentData().toString().split(':');
  o.burr.diameterMm = first[0].toDouble();
  o.burr.type = first[1] == "diamond" ? sim::BurrType::Diamond : sim::BurrType::Cutting;
  if (!o.allowsBurrSize(o.burr.diameterMm)) o.burr.diameterMm = o.burrSizesMm.front();
  o.output = output_->currentData().toString() == "hmd" ? session::Output::Hmd : session::Output::Window;
  o.screen = screen_->currentData().isValid() ? screen_->currentData().toInt() : -1;
  o.profilePath = profile_->currentData().toString();
  if (record_->isChecked()) {
    if (folder_->text().trimmed().isEmpty()) return fail(tr("Choose a recording folder, or untick Record."));
    o.recordFolder = folder_->text().trimmed();
    if (cameras_->isChecked()) o.camerasHz = 10.0;
    recording::parseCompression(cameraCompression_->currentData().toString().toStdString(), &o.cameraCompression);
  }
  o.eyeTracker = eyeTracker_->text().trimmed();
  return o;
}

void SessionDock::onStart() {
  QString error;
  const auto o = options(&error);
  if (!o || !supervisor_->start(*o, &error)) appendLog(tr("Not started: %1").arg(error));
}

void SessionDock::onStateChanged() {
  const bool running = supervisor_->running();
  // A session starts with its sound on: a muted dock mutes it once it is connected (Running).
  const bool connected = supervisor_->state() == SessionSupervisor::State::Running;
  if (connected && !wasConnected_ && mute_->isChecked()) supervisor_->sendCommand(session::command::kMute, {{"on", true}});
  wasConnected_ = connected;
  state_->setText(SessionSupervisor::stateText(supervisor_->state()));
  const bool bad = supervisor_->state() == SessionSupervisor::State::Crashed ||
                   supervisor_->state() == SessionSupervisor::State::Hung ||
                   supervisor_->state() == SessionSupervisor::State::Killed ||
                   supervisor_->state() == SessionSupervisor::State::FailedToStart;
  state_->setStyleSheet(bad ? "font-weight: bold; color: #c62828" : "font-weight: bold");
  start_->setEnabled(!running);
  stop_->setEnabled(running);
  recordToggle_->setEnabled(running);
  reset_->setEnabled(running);
  calibrate_->setEnabled(running && !supervisor_->options().eyeTracker.isEmpty());
  if (!running) {
    warning_->clear();
    eyes_->clear();
    nearest_->clear();
  }
}

void SessionDock::onStatus() {
  const SessionSupervisor::Status& s = supervisor_->status();
  live_->setText(tr("%1 frames/s, haptic %2 Hz (worst tick %3 us), %4, drill %5\n%6")
                     .arg(s.frameHz, 0, 'f', 1)
                     .arg(s.hapticHz, 0, 'f', 0)
                     .arg(s.worstTickUs, 0, 'f', 0)
                     .arg(s.burr)
                     .arg(s.drillOn ? tr("on") : tr("off"))
                     .arg(s.recording ? tr("recording: %1 in %2 file(s)").arg(sizeText(s.recordingBytes)).arg(s.recordingFiles.size())
                                      : tr("not recording")));
  recordToggle_->setText(s.recording ? tr("Stop recording") : tr("New recorded trial"));
  recordToggle_->setToolTip(s.recording ? tr("Close the recording; drilling goes on")
                                        : tr("Restart on the intact anatomy and record (a recording always starts intact)"));
  warning_->setText(s.warning.isEmpty() ? s.status : s.warning);
  if (s.nearestStructure.isEmpty()) nearest_->clear();
  else showCriticalDistance(nearest_, tr("Nearest critical: %1").arg(s.nearestStructure), s.nearestMm);
  if (s.eyeState.isEmpty()) {
    eyes_->clear();
  } else {
    QString text = tr("Eye tracker: %1, %2 gaze samples").arg(s.eyeState).arg(s.eyeSamples);
    if (s.calibrating) text += tr(", calibrating");
    if (std::isfinite(s.validationDeg)) text += tr(", validation %1 deg").arg(s.validationDeg, 0, 'f', 2);
    if (s.eyeState != "connected" && !s.eyeMessage.isEmpty()) text += " - " + s.eyeMessage;
    eyes_->setText(text);
    eyes_->setStyleSheet(s.eyeState == "connected" ? QString() : "color: #b26a00");
  }
}

void SessionDock::appendLog(const QString& line) {
  log_->appendPlainText(QDateTime::currentDateTime().toString("HH:mm:ss  ") + line);
}

}  // namespace fivrs
