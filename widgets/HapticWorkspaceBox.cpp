#include "HapticWorkspaceBox.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <cmath>

#include "devices/DevicesModel.h"
#include "devices/HapticDevice.h"
#include "devices/HapticWorkspaceSettings.h"
#include "devices/InputMixer.h"
#include "devices/PoseMath.h"

namespace fivrs {
namespace {

// The turn about the patient's superior axis (z) that takes the device's default mapping to `w`.
int turnDegrees(const devices::HapticWorkspace& w, const devices::HapticWorkspace& base) {
  const Vec3 x = sim::rotate(w.rotation, sim::rotate(devices::quatConjugate(base.rotation), Vec3{1, 0, 0}));
  return int(std::lround(std::atan2(x[1], x[0]) * 180.0 / M_PI));
}

}  // namespace

HapticWorkspaceBox::HapticWorkspaceBox(devices::DevicesModel* model, devices::InputMixer* mixer, QWidget* parent)
    : QWidget(parent), model_(model), mixer_(mixer) {
  setObjectName("haptic-workspace");
  auto* form = new QFormLayout(this);
  form->setContentsMargins(0, 0, 0, 0);
  title_ = new QLabel(this);
  title_->setWordWrap(true);
  form->addRow(title_);
  scale_ = new QDoubleSpinBox(this);
  scale_->setRange(0.1, 4.0);
  scale_->setSingleStep(0.05);
  scale_->setDecimals(2);
  scale_->setToolTip(tr("Millimetres of drill motion per millimetre of stylus motion (below 1: finer, and softer to the hand)"));
  form->addRow(tr("Motion scale"), scale_);
  turn_ = new QSpinBox(this);
  turn_->setRange(-180, 180);
  turn_->setSuffix(tr(" °"));
  turn_->setToolTip(tr("Turns the stylus' workspace about the patient's vertical: where you stand at the table"));
  form->addRow(tr("Workspace turned"), turn_);
  apply_ = new QPushButton(tr("Apply and save"), this);
  form->addRow(apply_);
  connect(apply_, &QPushButton::clicked, this, &HapticWorkspaceBox::apply);
  if (model_) {
    connect(model_, &QAbstractItemModel::rowsInserted, this, &HapticWorkspaceBox::findDevice);
    connect(model_, &QAbstractItemModel::rowsRemoved, this, &HapticWorkspaceBox::findDevice);
  }
  findDevice();
}

devices::HapticDevice* HapticWorkspaceBox::device() const { return device_.data(); }

void HapticWorkspaceBox::findDevice() {
  device_ = nullptr;
  for (int r = 0; model_ && r < model_->rowCount(); ++r)
    if (auto* h = qobject_cast<devices::HapticDevice*>(model_->device(r))) {
      device_ = h;
      break;
    }
  showMapping();
}

void HapticWorkspaceBox::showMapping() {
  const bool usable = device_ && mixer_;
  scale_->setEnabled(usable);
  turn_->setEnabled(usable);
  apply_->setEnabled(usable);
  if (!usable) {
    title_->setText(tr("No haptic device: its workspace is set here once one is connected."));
    return;
  }
  const devices::HapticWorkspace& w = mixer_->hapticWorkspace();
  title_->setText(tr("Workspace of %1").arg(device_->displayName()));
  scale_->setValue(w.scale);
  turn_->setValue(turnDegrees(w, device_->defaultWorkspace()));
}

void HapticWorkspaceBox::apply() {
  if (!device_ || !mixer_) return;
  QSettings settings;
  devices::HapticWorkspaceSettings fallback;
  fallback.mapping = device_->defaultWorkspace();
  devices::HapticWorkspaceSettings s =
      devices::HapticWorkspaceSettings::load(settings, device_->workspaceKey(), fallback);
  s.mapping.scale = scale_->value();
  const sim::Quat turn = devices::quatFromRotationVector({0, 0, turn_->value() * M_PI / 180.0});
  s.mapping.rotation = devices::quatNormalized(devices::quatMultiply(turn, device_->defaultWorkspace().rotation));
  s.save(settings, device_->workspaceKey());
  mixer_->setHapticWorkspace(s.mapping, s.absoluteOffset ? devices::InputMixer::WorkspaceAnchor::Absolute
                                                         : devices::InputMixer::WorkspaceAnchor::KeepGoal);
  showMapping();
}

}  // namespace fivrs
