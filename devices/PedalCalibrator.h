#pragma once
// Calibrating a joystick pedal as the Devices dock does it, without widgets: pick the axis, capture
// its raw value with the foot off (rest) and with the pedal pressed fully (press), in either order.
// Once both are there and far enough apart, the pedal uses them at once and they are saved for
// that device (PedalSettings). An inverted axis (rest above press) needs nothing special. The new
// calibration must see the pedal at rest again before it arms (JoystickPedal::setMapping).
#include <QObject>
#include <QPointer>
#include <QSettings>
#include <optional>

#include "JoystickPedal.h"

namespace fivrs::devices {

class PedalCalibrator : public QObject {
  Q_OBJECT
 public:
  // Saves through `settings` (not owned; it must outlive the calibrator); null: PedalSettings::openShared().
  explicit PedalCalibrator(QSettings* settings = nullptr, QObject* parent = nullptr);

  // Starts from the pedal's axis; forgets what was captured for another pedal.
  void setPedal(JoystickPedal* pedal);
  JoystickPedal* pedal() const { return pedal_.data(); }
  void setAxis(int axis);
  int axis() const { return axis_; }

  // The chosen axis' raw value now (0 before it reported) and whether it has reported.
  int liveRaw() const;
  bool liveSeen() const;

  // False, with what to do, when there is no pedal or the axis has not reported.
  bool captureRest(QString* error = nullptr);
  bool capturePress(QString* error = nullptr);
  std::optional<int> rest() const { return rest_; }
  std::optional<int> press() const { return press_; }

  // What was captured and what is in use, or what is wrong ("Axis 0 moved only 12 ...").
  QString stateText() const;

 signals:
  void changed();
  // The pedal took a new calibration (it is saved unless the pedal has no device identity).
  void applied();

 private:
  bool capture(std::optional<int>* slot, QString* error);
  void applyIfComplete();

  QSettings* settings_;
  QPointer<JoystickPedal> pedal_;
  int axis_ = 0;
  std::optional<int> rest_;
  std::optional<int> press_;
  QString problem_;
};

}  // namespace fivrs::devices
