#include "DrillDock.h"

#include "CriticalDistanceLabel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLineEdit>
#include <QStandardPaths>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

#include "app/drilling/DrillSession.h"
#include "app/drilling/DrillSoundPlayer.h"
#include "devices/InputMixer.h"

namespace fivrs {

DrillDock::DrillDock(DrillSession* session, DrillSoundPlayer* sound, QWidget* parent)
    : QWidget(parent), session_(session), sound_(sound) {
  auto* layout = new QVBoxLayout(this);
  auto* buttons = new QHBoxLayout;
  start_ = new QPushButton(tr("Start session"), this);
  start_->setToolTip(tr("Drill the active data set (its segmentation is the material)"));
  drill_ = new QPushButton(tr("Drill on"), this);
  drill_->setCheckable(true);
  drill_->setToolTip(tr("Without a foot pedal the drill runs only when switched on here or with Space"));
  buttons->addWidget(start_);
  buttons->addWidget(drill_);
  layout->addLayout(buttons);

  auto* form = new QFormLayout;
  size_ = new QComboBox(this);
  for (double d : {1.0, 2.0, 4.0, 6.0}) size_->addItem(tr("%1 mm").arg(d), d);
  size_->setCurrentIndex(2);
  type_ = new QComboBox(this);
  type_->addItem(tr("Cutting"), int(sim::BurrType::Cutting));
  type_->addItem(tr("Diamond"), int(sim::BurrType::Diamond));
  auto* burr = new QHBoxLayout;
  burr->addWidget(size_);
  burr->addWidget(type_);
  form->addRow(tr("Burr"), burr);
  speed_ = new QSlider(Qt::Horizontal, this);
  speed_->setRange(0, 100);
  speed_->setValue(100);
  speed_->setToolTip(tr("Drill speed when no foot pedal is attached (a pedal sets it itself)"));
  form->addRow(tr("Speed"), speed_);
  margin_ = new QDoubleSpinBox(this);
  margin_->setRange(0.1, 10.0);
  margin_->setSingleStep(0.1);
  margin_->setSuffix(tr(" mm"));
  margin_->setValue(session_->parameters().criticalMarginMm);
  margin_->setToolTip(tr("Warn when the burr surface comes this close to a critical segment"));
  form->addRow(tr("Critical margin"), margin_);
  fixture_ = new QCheckBox(tr("Virtual fixture: critical structures cannot be drilled"), this);
  form->addRow(fixture_);
  distanceFixture_ = new QDoubleSpinBox(this);
  distanceFixture_->setRange(0.0, 10.0);
  distanceFixture_->setSingleStep(0.5);
  distanceFixture_->setSuffix(tr(" mm"));
  distanceFixture_->setSpecialValueText(tr("off"));
  distanceFixture_->setValue(session_->parameters().distanceFixtureMm);
  distanceFixture_->setToolTip(tr("A force pushes the drill away from a critical structure once the burr is this close "
                                  "(measured by distance, before the burr touches it)"));
  form->addRow(tr("Fixture by distance"), distanceFixture_);
  irrigation_ = new QCheckBox(tr("Irrigation (I)"), this);
  irrigation_->setToolTip(tr("Saline at the burr: it cools the bone (the I key toggles it too)"));
  form->addRow(irrigation_);
  ctDensity_ = new QCheckBox(tr("Bone hardness from the CT's density"), this);
  ctDensity_->setChecked(session_->parameters().hardnessFromCt);
  ctDensity_->setToolTip(tr("Where a CT lies under the segmentation, cortical bone is harder than trabecular bone and "
                            "air cells give way; off: every voxel of a segment is as hard as the segment"));
  form->addRow(ctDensity_);
  mute_ = new QCheckBox(tr("Mute drill sound"), this);
  if (!sound_ || !sound_->available()) {
    mute_->setEnabled(false);
    mute_->setToolTip(sound_ ? sound_->unavailableReason() : tr("no sound output"));
  }
  form->addRow(mute_);
  // Recording: on by default, as FIVRS sessions are data; the participant is a study pseudonym.
  record_ = new QCheckBox(tr("Record the session (HDF5)"), this);
  record_->setChecked(true);
  folder_ = new QLineEdit(QDir(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation)).filePath("FIVRS recordings"), this);
  auto* browse = new QPushButton(tr("…"), this);
  browse->setMaximumWidth(32);
  auto* folderRow = new QHBoxLayout;
  folderRow->addWidget(folder_, 1);
  folderRow->addWidget(browse);
  participant_ = new QLineEdit("anonymous", this);
  participant_->setToolTip(tr("A pseudonym (never a patient's or trainee's real name): it is stored in every file"));
  form->addRow(record_);
  form->addRow(tr("Folder"), folderRow);
  form->addRow(tr("Participant"), participant_);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Recording folder"), folder_->text());
    if (!dir.isEmpty()) folder_->setText(dir);
  });
  layout->addLayout(form);

  auto* live = new QFormLayout;
  force_ = new QProgressBar(this);
  force_->setRange(0, 1000);
  force_->setTextVisible(false);
  forceText_ = new QLabel(tr("0.00 N"), this);
  auto* forceRow = new QHBoxLayout;
  forceRow->addWidget(force_, 1);
  forceRow->addWidget(forceText_);
  live->addRow(tr("Force"), forceRow);
  removed_ = new QLabel(tr("0.0 mm³"), this);
  live->addRow(tr("Removed"), removed_);
  nearest_ = new QLabel(tr("–"), this);
  live->addRow(tr("Nearest critical"), nearest_);
  temperature_ = new QLabel(tr("–"), this);
  temperature_->setToolTip(tr("Estimated from the cutting force, the drill speed and irrigation; a critical structure "
                              "held at 45 °C or more for a second raises a warning"));
  live->addRow(tr("Temperature"), temperature_);
  loop_ = new QLabel(tr("not running"), this);
  live->addRow(tr("Haptic loop"), loop_);
  layout->addLayout(live);
  warning_ = new QLabel(this);
  warning_->setStyleSheet("QLabel { color: white; background: #c0392b; font-weight: bold; padding: 4px; }");
  warning_->setVisible(false);
  layout->addWidget(warning_);
  notice_ = new QLabel(this);
  notice_->setObjectName("drill-notice");
  notice_->setWordWrap(true);
  notice_->setStyleSheet("QLabel { background: #f6e3a1; color: #4a3b00; padding: 4px; }");
  notice_->setVisible(false);
  layout->addWidget(notice_);

  auto* edits = new QHBoxLayout;
  undo_ = new QPushButton(tr("Undo stroke"), this);
  reset_ = new QPushButton(tr("Reset anatomy"), this);
  save_ = new QPushButton(tr("Save drilled…"), this);
  edits->addWidget(undo_);
  edits->addWidget(reset_);
  edits->addWidget(save_);
  layout->addLayout(edits);
  log_ = new QListWidget(this);
  log_->setMinimumHeight(80);
  layout->addWidget(log_, 1);

  connect(start_, &QPushButton::clicked, this, [this] {
    if (session_->active()) {
      session_->stop();
      return;
    }
    applyBurr();
    applyParameters();
    applyRecording();
    QString error;
    if (!session_->start(&error)) QMessageBox::warning(this, tr("Drilling"), error);
  });
  connect(drill_, &QPushButton::clicked, this, [this] { session_->mixer()->toggleDrill(); });
  connect(session_->mixer(), &devices::InputMixer::drillOnChanged, this, [this](bool on) {
    drill_->setChecked(on);
    drill_->setText(on ? tr("Drill off") : tr("Drill on"));
  });
  connect(size_, &QComboBox::currentIndexChanged, this, &DrillDock::applyBurr);
  connect(type_, &QComboBox::currentIndexChanged, this, &DrillDock::applyBurr);
  connect(speed_, &QSlider::valueChanged, this, [this](int v) { session_->mixer()->setDefaultSpeed(v / 100.0); });
  connect(margin_, &QDoubleSpinBox::valueChanged, this, &DrillDock::applyParameters);
  connect(fixture_, &QCheckBox::toggled, this, &DrillDock::applyParameters);
  connect(ctDensity_, &QCheckBox::toggled, this, &DrillDock::applyParameters);
  connect(irrigation_, &QCheckBox::toggled, session_, &DrillSession::setIrrigation);
  connect(session_, &DrillSession::irrigationChanged, this, [this](bool on) {
    const QSignalBlocker quiet(irrigation_);
    irrigation_->setChecked(on);
  });
  connect(distanceFixture_, &QDoubleSpinBox::valueChanged, this, &DrillDock::applyParameters);
  connect(mute_, &QCheckBox::toggled, this, [this](bool m) { if (sound_) sound_->setMuted(m); });
  connect(undo_, &QPushButton::clicked, session_, &DrillSession::undoStroke);
  connect(reset_, &QPushButton::clicked, session_, &DrillSession::resetAnatomy);
  connect(save_, &QPushButton::clicked, this, &DrillDock::saveRequested);
  connect(session_, &DrillSession::activeChanged, this, &DrillDock::onActiveChanged);
  connect(session_, &DrillSession::stateUpdated, this, &DrillDock::onStateUpdated);
  connect(session_, &DrillSession::eventLogged, this, &DrillDock::appendLog);
  connect(session_, &DrillSession::warningChanged, this, [this](const QString& text) {
    warning_->setText(text);
    warning_->setVisible(!text.isEmpty());
  });
  // A burr change from a device (pedal button, keyboard) shows up here.
  connect(session_->mixer(), &devices::InputMixer::burrChangeRequested, this, [this](const sim::Burr& b) {
    const QSignalBlocker s(size_), t(type_);
    const int i = size_->findData(b.diameterMm);
    if (i >= 0) size_->setCurrentIndex(i);
    type_->setCurrentIndex(b.type == sim::BurrType::Diamond ? 1 : 0);
  });
  onActiveChanged(false);
}

void DrillDock::applyBurr() {
  sim::Burr b;
  b.diameterMm = size_->currentData().toDouble();
  b.type = type_->currentData().toInt() == int(sim::BurrType::Diamond) ? sim::BurrType::Diamond : sim::BurrType::Cutting;
  session_->setBurr(b);
}

void DrillDock::applyRecording() {
  session_->setRecording(record_->isChecked() ? folder_->text() : QString(), participant_->text());
}

void DrillDock::applyParameters() {
  sim::DrillParameters p = session_->parameters();
  p.criticalMarginMm = margin_->value();
  p.virtualFixture = fixture_->isChecked();
  p.hardnessFromCt = ctDensity_->isChecked();
  p.distanceFixtureMm = distanceFixture_->value();
  session_->setParameters(p);
}

void DrillDock::onActiveChanged(bool active) {
  start_->setText(active ? tr("Stop session") : tr("Start session"));
  for (QWidget* w : {static_cast<QWidget*>(drill_), static_cast<QWidget*>(undo_), static_cast<QWidget*>(reset_),
                     static_cast<QWidget*>(save_)})
    w->setEnabled(active);
  // What a session records is fixed when it starts.
  for (QWidget* w : {static_cast<QWidget*>(record_), static_cast<QWidget*>(folder_), static_cast<QWidget*>(participant_)})
    w->setEnabled(!active);
  notice_->setText(active ? session_->noCriticalNotice() : QString());
  notice_->setVisible(active && !notice_->text().isEmpty());
  if (!active) {
    loop_->setText(tr("not running"));
    drill_->setChecked(false);
    drill_->setText(tr("Drill on"));
  }
}

void DrillDock::onStateUpdated() {
  const sim::DrillState& s = session_->state();
  const double f = std::sqrt(s.force[0] * s.force[0] + s.force[1] * s.force[1] + s.force[2] * s.force[2]);
  const double maxF = session_->parameters().maxForceN;
  force_->setValue(int(std::min(1.0, f / maxF) * 1000));
  forceText_->setText(tr("%1 N").arg(f, 0, 'f', 2));
  removed_->setText(tr("%1 mm³").arg(s.removedVolumeMm3, 0, 'f', 1));
  if (s.nearestCriticalSegment >= 0 && s.nearestCriticalMm < 1e8) {
    showCriticalDistance(nearest_, session_->segmentName(s.nearestCriticalSegment), s.nearestCriticalMm);
  } else {
    nearest_->setStyleSheet({});
    nearest_->setText(session_->knowsCriticalStructures() ? tr("measuring…") : tr("none known"));
  }
  // Heat: the burr, and the hottest critical structure when one is warmer than the body.
  QString heat = tr("burr %1 °C").arg(s.burrTemperatureC, 0, 'f', 1);
  int hottest = -1;
  for (int t = 0; t < s.criticalDistanceCount; ++t)
    if (hottest < 0 || s.criticalTemperatureC[t] > s.criticalTemperatureC[hottest]) hottest = t;
  if (hottest >= 0 && s.criticalTemperatureC[hottest] >= session_->parameters().thermal.bodyC + 0.5)
    heat += tr(", %1 %2 °C").arg(session_->criticalStructureName(hottest)).arg(s.criticalTemperatureC[hottest], 0, 'f', 1);
  temperature_->setText(heat);
  loop_->setText(tr("%1 Hz, worst tick %2 µs").arg(session_->tickRateHz(), 0, 'f', 0).arg(session_->worstTickMicros(), 0, 'f', 0));
}

void DrillDock::appendLog(const QString& text) {
  log_->addItem(text);
  while (log_->count() > 300) delete log_->takeItem(0);
  log_->scrollToBottom();
}

}  // namespace fivrs
