#include "PedalCalibrator.h"

#include "PedalSettings.h"

namespace fivrs::devices {

PedalCalibrator::PedalCalibrator(QSettings* settings, QObject* parent) : QObject(parent), settings_(settings) {}

void PedalCalibrator::setPedal(JoystickPedal* pedal) {
  if (pedal == pedal_) return;
  pedal_ = pedal;
  axis_ = pedal && pedal->mapping().speedAxis >= 0 ? pedal->mapping().speedAxis : 0;
  rest_.reset();
  press_.reset();
  problem_.clear();
  emit changed();
}

void PedalCalibrator::setAxis(int axis) {
  if (axis == axis_ || axis < 0) return;
  axis_ = axis;
  // A value captured on another axis means nothing for this one.
  rest_.reset();
  press_.reset();
  problem_.clear();
  emit changed();
}

int PedalCalibrator::liveRaw() const { return pedal_ ? pedal_->rawAxis(axis_) : 0; }

bool PedalCalibrator::liveSeen() const { return pedal_ && pedal_->isConnected() && pedal_->axisSeen(axis_); }

bool PedalCalibrator::captureRest(QString* error) { return capture(&rest_, error); }

bool PedalCalibrator::capturePress(QString* error) { return capture(&press_, error); }

bool PedalCalibrator::capture(std::optional<int>* slot, QString* error) {
  QString why;
  if (!pedal_) why = tr("No joystick pedal is chosen: pick one in the Devices dock first.");
  else if (!pedal_->isConnected()) why = tr("'%1' is not connected: plug it in again.").arg(pedal_->displayName());
  else if (!pedal_->axisSeen(axis_))
    why = tr("Axis %1 of '%2' has not reported a value yet: move the pedal, or pick another axis.")
              .arg(axis_).arg(pedal_->displayName());
  if (!why.isEmpty()) {
    if (error) *error = why;
    return false;
  }
  *slot = pedal_->rawAxis(axis_);
  applyIfComplete();
  emit changed();
  return true;
}

void PedalCalibrator::applyIfComplete() {
  problem_.clear();
  if (!rest_ || !press_ || !pedal_) return;
  PedalCalibration c;
  c.axis = axis_;
  c.range = {*rest_, *press_};
  problem_ = c.problem();
  if (!problem_.isEmpty()) return;
  JoystickMapping mapping = pedal_->mapping();
  mapping.speedAxis = c.axis;
  mapping.calibration = c.range;
  pedal_->setMapping(mapping);
  if (!pedal_->identity().node.isEmpty()) {
    const std::unique_ptr<QSettings> shared = settings_ ? nullptr : PedalSettings::openShared();
    PedalSettings(settings_ ? *settings_ : *shared).setCalibration(pedal_->identity().settingsKey(), c);
  }
  emit applied();
}

QString PedalCalibrator::stateText() const {
  if (!pedal_) return tr("No joystick pedal.");
  if (!problem_.isEmpty()) return problem_;
  auto value = [](const std::optional<int>& v) { return v ? QString::number(*v) : tr("not captured"); };
  const JoystickCalibration& inUse = pedal_->mapping().calibration;
  QString s = tr("Axis %1: rest %2, full press %3.").arg(axis_).arg(value(rest_), value(press_));
  if (pedal_->mapping().speedAxis == axis_)
    s += tr(" In use: rest %1, full press %2%3.")
             .arg(inUse.rawReleased)
             .arg(inUse.rawPressed)
             .arg(inUse.isInverted() ? tr(" (inverted axis)") : QString());
  return s;
}

}  // namespace fivrs::devices
