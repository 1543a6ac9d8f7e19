#pragma once
// What the user chose for a joystick in the Devices dock, saved per device (JoystickIdentity::
// settingsKey(), e.g. "06a3-0763") in QSettings as HapticWorkspaceSettings does:
//   devices/pedals/<key>/use_as_pedal   true: a joystick that is not a known pedal is used as one
//   devices/pedals/<key>/calibration    JSON {"axis": 0, "rest": -32767, "press": 32767}
// The monitor reads them when the joystick appears. They live in the organisation's "Devices"
// settings (~/.config/FIVRS/Devices.conf), not the application's, so what the workstation's dock
// saved holds in fivrs-session too.
#include <QSettings>
#include <QString>
#include <memory>
#include <optional>

#include "JoystickPedal.h"

namespace fivrs::devices {

struct PedalCalibration {
  int axis = 0;
  JoystickCalibration range;

  // Less travel than this between rest and full press is noise, not a pedal (about 3 % of the range).
  static constexpr int kMinTravel = 2000;
  // Empty when usable; else a sentence saying what is wrong and what to do.
  QString problem() const;
};

class PedalSettings {
 public:
  explicit PedalSettings(QSettings& settings) : settings_(settings) {}
  // The settings both applications share (QCoreApplication's organisation, application "Devices").
  static std::unique_ptr<QSettings> openShared();

  bool useAsPedal(const QString& key) const;
  void setUseAsPedal(const QString& key, bool use);
  // The saved calibration, or nothing (none saved, or what is saved is wrong: *error says so).
  std::optional<PedalCalibration> calibration(const QString& key, QString* error = nullptr) const;
  void setCalibration(const QString& key, const PedalCalibration& calibration);
  // The mapping with the saved axis and range, if any.
  JoystickMapping apply(const QString& key, JoystickMapping mapping, QString* error = nullptr) const;

  static QString useKey(const QString& key);
  static QString calibrationKey(const QString& key);

 private:
  QSettings& settings_;
};

}  // namespace fivrs::devices
