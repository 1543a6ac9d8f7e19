#include "PedalBox.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "devices/DeviceMonitor.h"
#include "devices/DevicesModel.h"
#include "devices/JoystickPedal.h"
#include "devices/PedalCalibrator.h"

namespace fivrs {

PedalBox::PedalBox(devices::DevicesModel* model, QWidget* parent)
    : QWidget(parent), model_(model), calibrator_(new devices::PedalCalibrator(nullptr, this)) {
  setObjectName("pedal-box");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  unusedLayout_ = new QVBoxLayout;
  layout->addLayout(unusedLayout_);

  // Shown only while there is a joystick pedal; the state line below says what to do otherwise.
  calibration_ = new QWidget(this);
  auto* form = new QFormLayout(calibration_);
  form->setContentsMargins(0, 0, 0, 0);
  pedal_ = new QComboBox(this);
  pedal_->setObjectName("pedal-choice");
  form->addRow(tr("Joystick pedal"), pedal_);
  axis_ = new QSpinBox(this);
  axis_->setRange(0, 63);
  axis_->setToolTip(tr("The axis that runs the drill (on rudder pedals a toe brake, not the rudder, which rests in the middle)"));
  form->addRow(tr("Axis"), axis_);
  live_ = new QProgressBar(this);
  live_->setRange(-32768, 32767);
  live_->setFormat(QStringLiteral("%v"));
  live_->setToolTip(tr("The axis' raw reading now"));
  form->addRow(tr("Reading"), live_);
  auto* buttons = new QHBoxLayout;
  captureRest_ = new QPushButton(tr("Capture rest"), this);
  captureRest_->setToolTip(tr("Foot off the pedal, then click"));
  capturePress_ = new QPushButton(tr("Capture full press"), this);
  capturePress_->setToolTip(tr("Press the pedal fully and hold it, then click (Space or Enter if your hands are busy)"));
  stopUsing_ = new QPushButton(tr("Stop using as pedal"), this);
  stopUsing_->setToolTip(tr("For a joystick you assigned: it goes back to the unused joysticks"));
  buttons->addWidget(captureRest_);
  buttons->addWidget(capturePress_);
  buttons->addWidget(stopUsing_);
  form->addRow(buttons);
  layout->addWidget(calibration_);
  state_ = new QLabel(this);
  state_->setObjectName("pedal-state");
  state_->setWordWrap(true);
  layout->addWidget(state_);
  error_ = new QLabel(this);
  error_->setWordWrap(true);
  error_->setStyleSheet(QStringLiteral("color: #c62828;"));
  layout->addWidget(error_);

  connect(pedal_, &QComboBox::currentIndexChanged, this, &PedalBox::choosePedal);
  connect(axis_, &QSpinBox::valueChanged, calibrator_, &devices::PedalCalibrator::setAxis);
  connect(captureRest_, &QPushButton::clicked, this, [this] { capture(true); });
  connect(capturePress_, &QPushButton::clicked, this, [this] { capture(false); });
  connect(stopUsing_, &QPushButton::clicked, this, [this] {
    QString error;
    if (!monitor_ || !monitor_->stopUsingAsPedal(calibrator_->pedal(), &error)) error_->setText(error);
  });
  connect(calibrator_, &devices::PedalCalibrator::changed, this, &PedalBox::refreshLive);
  if (model_) {
    connect(model_, &QAbstractItemModel::rowsInserted, this, &PedalBox::listPedals);
    connect(model_, &QAbstractItemModel::rowsRemoved, this, &PedalBox::listPedals);
  }
  // The mixer reads the pedal only while a session runs; calibrating happens before, so the box
  // reads it itself (non-blocking, the same thread as the mixer).
  connect(&timer_, &QTimer::timeout, this, &PedalBox::refreshLive);
  timer_.start(50);
  listPedals();
  listUnused();
  refreshLive();
}

void PedalBox::setMonitor(devices::DeviceMonitor* monitor) {
  if (monitor_) monitor_->disconnect(this);
  monitor_ = monitor;
  if (monitor_) connect(monitor_, &devices::DeviceMonitor::unusedJoysticksChanged, this, &PedalBox::listUnused);
  listUnused();
}

void PedalBox::listUnused() {
  for (QWidget* row : unusedRows_) row->deleteLater();
  unusedRows_.clear();
  unusedLabels_.clear();
  useButtons_.clear();
  if (!monitor_) return;
  for (const devices::JoystickIdentity& j : monitor_->unusedJoysticks()) {
    auto* rowWidget = new QWidget(this);
    auto* row = new QHBoxLayout(rowWidget);
    row->setContentsMargins(0, 0, 0, 0);
    auto* label = new QLabel(tr("not used: joystick %1").arg(j.describe()), rowWidget);
    label->setWordWrap(true);
    label->setToolTip(tr("%1 is not a known foot pedal (a gamepad or a SpaceMouse also appears as a joystick); "
                         "it is never read unless you use it as a pedal.").arg(j.node));
    auto* use = new QPushButton(tr("Use as pedal"), rowWidget);
    const QString node = j.node;
    connect(use, &QPushButton::clicked, this, [this, node] {
      QString error;
      if (monitor_ && !monitor_->useJoystickAsPedal(node, &error)) error_->setText(error);
    });
    row->addWidget(label, 1);
    row->addWidget(use);
    unusedLayout_->addWidget(rowWidget);
    unusedRows_.append(rowWidget);
    unusedLabels_.append(label);
    useButtons_.append(use);
  }
}

void PedalBox::listPedals() {
  devices::JoystickPedal* current = calibrator_->pedal();
  QList<QPointer<devices::JoystickPedal>> found;
  for (int r = 0; model_ && r < model_->rowCount(); ++r)
    if (auto* p = qobject_cast<devices::JoystickPedal*>(model_->device(r))) found.append(p);
  if (found == pedals_) return;
  pedals_ = found;
  const QSignalBlocker block(pedal_);
  pedal_->clear();
  int keep = -1;
  for (int i = 0; i < pedals_.size(); ++i) {
    pedal_->addItem(pedals_[i]->displayName());
    if (pedals_[i] == current) keep = i;
  }
  // A pedal that was just assigned or plugged in is the one the user wants to calibrate.
  const int index = keep >= 0 ? keep : static_cast<int>(pedals_.size()) - 1;
  pedal_->setCurrentIndex(index);
  choosePedal(index);
}

void PedalBox::choosePedal(int index) {
  devices::JoystickPedal* p = index >= 0 && index < pedals_.size() ? pedals_[index].data() : nullptr;
  calibrator_->setPedal(p);
  const QSignalBlocker block(axis_);
  axis_->setValue(calibrator_->axis());
  error_->clear();
  refreshLive();
}

void PedalBox::capture(bool rest) {
  QString error;
  const bool ok = rest ? calibrator_->captureRest(&error) : calibrator_->capturePress(&error);
  error_->setText(ok ? QString() : error);
}

void PedalBox::refreshLive() {
  devices::JoystickPedal* p = calibrator_->pedal();
  const bool usable = p && p->isConnected();
  for (QWidget* w : {static_cast<QWidget*>(axis_), static_cast<QWidget*>(captureRest_), static_cast<QWidget*>(capturePress_)})
    w->setEnabled(usable);
  stopUsing_->setEnabled(p && monitor_ && devices::DeviceMonitor::isAssigned(*p));
  calibration_->setVisible(p != nullptr);
  if (!p) {
    live_->setValue(live_->minimum());
    state_->setText(tr("No joystick pedal: a known USB pedal appears here when plugged in, another joystick once "
                       "you use it as a pedal."));
    return;
  }
  if (usable && isVisible()) p->poll();
  live_->setValue(calibrator_->liveRaw());
  QString text = calibrator_->stateText();
  if (const QString why = p->notArmedReason(); !why.isEmpty()) text += QLatin1Char('\n') + tr("Not armed: %1.").arg(why);
  else if (usable) text += QLatin1Char('\n') + p->detail();
  state_->setText(text);
}

}  // namespace fivrs
