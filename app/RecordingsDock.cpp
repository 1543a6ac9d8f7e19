#include "RecordingsDock.h"

#include <QBrush>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QPalette>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStringList>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "ForcePlot.h"
#include "ReplayModel.h"
#include "core/RemovedVolume.h"
#include "io/replay/ReplayCarving.h"
#include "model/Document.h"
#include "sim/streams/Burr.h"
#include "widgets/View3DWidget.h"

namespace fivrs {

namespace {

constexpr double kSliderStepsPerSecond = 1000.0;  // the timeline moves in milliseconds
constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0};

QString clockText(double seconds) {
  const double s = std::max(0.0, seconds);
  const int minutes = int(s / 60);
  return QStringLiteral("%1:%2").arg(minutes).arg(s - 60.0 * minutes, 4, 'f', 1, QChar('0'));
}

QString describeEvent(const recording::RecordedEvent& e) {
  const QString v = QString::fromStdString(e.value);
  const std::string& k = e.kind;
  if (k == "drill_on") return RecordingsDock::tr("Drill on");
  if (k == "drill_off") return RecordingsDock::tr("Drill off");
  if (k == "burr_change") return RecordingsDock::tr("Burr: %1").arg(v);
  if (k == "warning_enter") return RecordingsDock::tr("Near %1 (%2 mm)").arg(v).arg(e.number, 0, 'f', 1);
  if (k == "warning_leave") return RecordingsDock::tr("Clear of %1").arg(v);
  if (k == "critical_violation") return RecordingsDock::tr("Critical: %1 drilled").arg(v);
  if (k == "stroke_undone") return RecordingsDock::tr("Stroke undone (%1 voxels back)").arg(v);
  if (k == "reset") return RecordingsDock::tr("Anatomy reset (%1 voxels back)").arg(v);
  if (k == "device_disconnected") return RecordingsDock::tr("Device disconnected");
  if (k == "device_connected") return RecordingsDock::tr("Device connected");
  if (k == "clutch_on") return RecordingsDock::tr("Clutch pressed");
  if (k == "clutch_off") return RecordingsDock::tr("Clutch released");
  if (k == "eye_calibration_start") return RecordingsDock::tr("Eye-tracker calibration started");
  if (k == "eye_calibration_result") return RecordingsDock::tr("Eye-tracker validation: %1").arg(v);
  if (k == "eye_tracker_connected") return RecordingsDock::tr("Eye tracker connected");
  if (k == "eye_tracker_lost") return RecordingsDock::tr("Eye tracker lost");
  return v.isEmpty() ? QString::fromStdString(k) : QString::fromStdString(k) + ": " + v;
}

}  // namespace

RecordingsDock::RecordingsDock(Document* document, View3DWidget* view3D, QWidget* parent)
    : QWidget(parent), document_(document), view3D_(view3D), model_(new ReplayModel(this)) {
  chooseSession_ = [this](const QString& folder, const QStringList& sessions) {
    bool ok = false;
    const QString s = QInputDialog::getItem(this, tr("Choose a session"),
                                            tr("Sessions recorded in %1:").arg(QDir::toNativeSeparators(folder)),
                                            sessions, sessions.size() - 1, false, &ok);  // ids sort by start time
    return ok ? s : QString();
  };
  chooseAnatomy_ = [this](const QString& name, const QString& why) {
    QMessageBox::information(this, tr("Anatomy not found"), why);
    return QFileDialog::getOpenFileName(this, tr("Where is the anatomy '%1'?").arg(name), QString(),
                                        tr("Volumes (*.nrrd *.nhdr *.nii *.nii.gz *.mha *.mhd *.dcm);;All files (*)"));
  };
  buildUi();

  connect(model_, &ReplayModel::recordingChanged, this, &RecordingsDock::onRecordingChanged);
  connect(model_, &ReplayModel::timeChanged, this, &RecordingsDock::onTimeChanged);
  connect(model_, &ReplayModel::playingChanged, this, [this](bool playing) {
    playButton_->setText(playing ? tr("Pause") : tr("Play"));
  });
  connect(model_, &ReplayModel::speedChanged, this, [this](double speed) {
    const int i = speedCombo_->findData(speed);
    if (i >= 0) speedCombo_->setCurrentIndex(i);
  });
  connect(document_, &Document::activeDatasetChanged, this, &RecordingsDock::updateDrill);
  connect(document_, &Document::datasetsChanged, this, &RecordingsDock::onDatasetsChanged);
  onRecordingChanged();
}

RecordingsDock::~RecordingsDock() = default;

void RecordingsDock::buildUi() {
  auto* layout = new QVBoxLayout(this);
  openButton_ = new QPushButton(tr("Open recording..."), this);
  auto* menu = new QMenu(openButton_);
  menu->addAction(tr("Recording file (.h5)..."), this, &RecordingsDock::openFileWithDialog);
  menu->addAction(tr("Recording folder..."), this, &RecordingsDock::openFolderWithDialog);
  openButton_->setMenu(menu);
  layout->addWidget(openButton_);

  infoLabel_ = new QLabel(this);
  infoLabel_->setWordWrap(true);
  infoLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  warningsLabel_ = new QLabel(this);
  warningsLabel_->setWordWrap(true);
  warningsLabel_->setStyleSheet("color: #b36b00;");
  errorLabel_ = new QLabel(this);
  errorLabel_->setWordWrap(true);
  errorLabel_->setStyleSheet("color: #c0392b;");
  errorLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  errorLabel_->hide();
  for (QLabel* l : {infoLabel_, warningsLabel_, errorLabel_}) layout->addWidget(l);

  timeline_ = new QSlider(Qt::Horizontal, this);
  layout->addWidget(timeline_);
  auto* controls = new QHBoxLayout;
  playButton_ = new QPushButton(tr("Play"), this);
  speedCombo_ = new QComboBox(this);
  for (double s : kSpeeds) speedCombo_->addItem(QStringLiteral("%1x").arg(s), s);
  speedCombo_->setCurrentIndex(2);
  speedCombo_->setToolTip(tr("Replay speed"));
  timeLabel_ = new QLabel(this);
  timeLabel_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  controls->addWidget(playButton_);
  controls->addWidget(speedCombo_);
  controls->addWidget(timeLabel_, 1);
  layout->addLayout(controls);
  stateLabel_ = new QLabel(this);
  stateLabel_->setWordWrap(true);
  layout->addWidget(stateLabel_);
  removedButton_ = new QPushButton(tr("Show removed volume"), this);
  removedButton_->setToolTip(tr("What the session had drilled away by the replay time, coloured by segment "
                                "(critical structures in red) over the faint intact anatomy"));
  removedButton_->setEnabled(false);
  layout->addWidget(removedButton_);
  connect(removedButton_, &QPushButton::clicked, this, [this] { showRemovedVolume(); });

  forcePlot_ = new ForcePlot(this);
  layout->addWidget(forcePlot_, 1);
  layout->addWidget(new QLabel(tr("Events (click to go there):"), this));
  events_ = new QListWidget(this);
  layout->addWidget(events_, 1);

  connect(timeline_, &QSlider::valueChanged, this, [this](int v) { model_->setTime(v / kSliderStepsPerSecond); });
  // Playback would pull the handle from under the user's mouse: paused while dragging.
  connect(timeline_, &QSlider::sliderPressed, this, [this] {
    resumeAfterScrub_ = model_->playing();
    model_->pause();
  });
  connect(timeline_, &QSlider::sliderReleased, this, [this] {
    if (resumeAfterScrub_) model_->play();
  });
  connect(playButton_, &QPushButton::clicked, model_, &ReplayModel::togglePlaying);
  connect(speedCombo_, &QComboBox::currentIndexChanged, this,
          [this](int i) { model_->setSpeed(speedCombo_->itemData(i).toDouble()); });
  connect(forcePlot_, &ForcePlot::timeClicked, model_, &ReplayModel::setTime);
  connect(events_, &QListWidget::itemClicked, this, &RecordingsDock::onEventClicked);
}

bool RecordingsDock::showRemovedVolume() {
  const std::shared_ptr<Dataset> replay = model_->dataset();
  if (!replay) return false;
  const std::vector<uint8_t> removed = recording::removedMaskAt(model_->recording(), replay->geometry(), model_->time());
  auto view = std::const_pointer_cast<Dataset>(removedVolumeView(*replay, removed));
  view->name = tr("%1 (removed volume at %2 s)")
                   .arg(QString::fromStdString(model_->recording().meta.sessionId))
                   .arg(model_->time(), 0, 'f', 1)
                   .toStdString();
  document_->setActiveIndex(document_->addDataset(view));
  emit statusMessage(tr("Showing %1").arg(QString::fromStdString(view->name)));
  return true;
}

void RecordingsDock::openFileWithDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open recording"), QString(),
                                                    tr("FIVRS recordings (*.h5);;All files (*)"));
  if (!path.isEmpty()) openInteractively(path);
}

void RecordingsDock::openFolderWithDialog() {
  const QString path = QFileDialog::getExistingDirectory(this, tr("Open recording folder"));
  if (!path.isEmpty()) openInteractively(path);
}

void RecordingsDock::openInteractively(const QString& path) {
  if (!openRecording(path) && !lastError_.isEmpty())
    QMessageBox::warning(this, tr("Cannot replay the recording"), lastError_);
}

void RecordingsDock::fail(const QString& message) {
  lastError_ = message;
  errorLabel_->setText(message);
  errorLabel_->setVisible(!message.isEmpty());
  if (!message.isEmpty()) emit statusMessage(message);
}

bool RecordingsDock::replayShown() const {
  return attached_ && model_->dataset() && document_->activeDataset() == model_->dataset();
}

void RecordingsDock::onRecordingChanged() {
  const bool has = model_->hasRecording();
  for (QWidget* w : std::initializer_list<QWidget*>{timeline_, playButton_, speedCombo_, forcePlot_, events_, removedButton_})
    w->setEnabled(has);
  events_->clear();
  eventsDone_ = std::size_t(-1);
  if (!has) {
    infoLabel_->setText(tr("No recording open. A recorded session is a folder of .h5 batch files "
                           "(fivrs-cli drill --out DIR writes one)."));
    warningsLabel_->hide();
    timeline_->setRange(0, 0);
    forcePlot_->setSeries({}, 1.0);
    onTimeChanged(0.0);
    return;
  }
  const recording::Recording& rec = model_->recording();
  const QString duration = clockText(model_->duration());
  infoLabel_->setText(tr("<b>Session</b> %1<br><b>Participant</b> %2<br><b>Anatomy</b> %3<br>"
                         "<b>Duration</b> %4 &nbsp; <b>Files</b> %5 &nbsp; <b>Voxel removals</b> %6")
                          .arg(QString::fromStdString(rec.meta.sessionId).toHtmlEscaped(),
                               QString::fromStdString(rec.meta.participant).toHtmlEscaped(),
                               QString::fromStdString(rec.meta.anatomy).toHtmlEscaped(), duration)
                          .arg(rec.files.size())
                          .arg(rec.removals.size()));
  QStringList files;
  for (const std::string& f : rec.files) files << QDir::toNativeSeparators(QString::fromStdString(f));
  infoLabel_->setToolTip(tr("Opened from %1\nFiles:\n%2").arg(QDir::toNativeSeparators(sourcePath_), files.join('\n')));
  QStringList warnings;
  for (const std::string& w : rec.warnings) warnings << QString::fromStdString(w);
  warningsLabel_->setText(warnings.join('\n'));
  warningsLabel_->setVisible(!warnings.isEmpty());

  timeline_->setRange(0, int(std::lround(model_->duration() * kSliderStepsPerSecond)));
  timeline_->setSingleStep(100);
  timeline_->setPageStep(int(std::clamp(model_->duration() * 100.0, 1000.0, 60000.0)));
  forcePlot_->setSeries(model_->forceMagnitudeSeries(), model_->duration());
  for (const recording::RecordedEvent& e : rec.events) {
    auto* item = new QListWidgetItem(QStringLiteral("%1  %2").arg(clockText(e.time), describeEvent(e)), events_);
    item->setData(Qt::UserRole, e.time);
  }
  onTimeChanged(model_->time());
}

void RecordingsDock::onTimeChanged(double t) {
  {
    const QSignalBlocker block(timeline_);  // the model moved it: do not seek back
    timeline_->setValue(int(std::lround(t * kSliderStepsPerSecond)));
  }
  timeLabel_->setText(QStringLiteral("%1 / %2").arg(clockText(t), clockText(model_->duration())));
  forcePlot_->setCursorTime(t);
  if (model_->hasRecording()) {
    const Vec3 f = model_->forceAt(t);
    const double n = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    QString state = tr("%1, drill %2, |F| %3 N, %4 voxels removed")
                        .arg(QString::fromStdString(sim::burrLabel(model_->burrAt(t))),
                             model_->drillOnAt(t) ? tr("on") : tr("off"))
                        .arg(n, 0, 'f', 2)
                        .arg(model_->removedVoxels());
    for (const std::string& w : model_->warningsAt(t)) state += tr(", near %1").arg(QString::fromStdString(w));
    stateLabel_->setText(state);
  } else {
    stateLabel_->clear();
  }
  updateEventColours(t);
  updateDrill();
}

void RecordingsDock::onDatasetsChanged() {
  if (!attached_ || !model_->dataset()) return;
  for (int i = 0; i < document_->datasetCount(); ++i)
    if (document_->dataset(i) == model_->dataset()) return;
  // The user closed the replayed data set: the replay ends with it.
  attached_ = false;
  model_->clear();
  sourcePath_.clear();
  updateDrill();
}

void RecordingsDock::updateDrill() {
  const std::optional<sim::Pose> pose =
      replayShown() ? model_->burrPoseAt(model_->time()) : std::optional<sim::Pose>();
  if (!pose) {
    // Only undo what the replay did: a live session may own the drill and the overlay now.
    if (drillShown_) view3D_->hideDrill();
    if (!overlayShown_.isEmpty() && view3D_->overlayText() == overlayShown_) view3D_->setOverlayText(QString());
    drillShown_ = false;
    if (!overlayShown_.isEmpty()) {
      overlayShown_.clear();
      emit warningChanged(QString());
    }
    return;
  }
  const double t = model_->time();
  const sim::Burr burr = model_->burrAt(t);
  const std::vector<std::string> warnings = model_->warningsAt(t);
  view3D_->setDrill(pose->position, pose->axis(), burr.diameterMm, burr.type == sim::BurrType::Diamond,
                    model_->drillOnAt(t), !warnings.empty());
  drillShown_ = true;
  const QString overlay = warnings.empty() ? QString() : tr("Replay: near %1").arg(QString::fromStdString(warnings.front()));
  if (overlay != overlayShown_) {
    // Over our own text or none only: a live session's message stays.
    if (view3D_->overlayText().isEmpty() || view3D_->overlayText() == overlayShown_) view3D_->setOverlayText(overlay);
    overlayShown_ = overlay;
    emit warningChanged(overlay);
  }
}

void RecordingsDock::updateEventColours(double t) {
  const std::size_t done = model_->eventCountAt(t);
  if (done == eventsDone_) return;
  eventsDone_ = done;
  // What has not happened yet at the replay time is greyed.
  const QBrush past = palette().brush(QPalette::Text), future = palette().brush(QPalette::PlaceholderText);
  for (int i = 0; i < events_->count(); ++i) events_->item(i)->setForeground(std::size_t(i) < done ? past : future);
  if (done > 0 && int(done) <= events_->count()) events_->scrollToItem(events_->item(int(done) - 1));
}

void RecordingsDock::onEventClicked(QListWidgetItem* item) {
  if (item) model_->setTime(item->data(Qt::UserRole).toDouble());
}

}  // namespace fivrs
