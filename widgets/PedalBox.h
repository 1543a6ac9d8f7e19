#pragma once
// Joystick pedals in the Devices dock. Joysticks that are not used as pedals (a gamepad, a
// SpaceMouse through the joystick API, a pedal whose USB IDs are not known) are listed as
// "not used: joystick X (vendor:product)" with a "Use as pedal" button (saved for that device,
// devices::DeviceMonitor::useJoystickAsPedal). For a joystick pedal: pick the axis, watch its live
// bar, capture rest and full press (devices::PedalCalibrator: applied at once, saved per device),
// and read why the pedal is not armed when it is not.
#include <QList>
#include <QPointer>
#include <QTimer>
#include <QWidget>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QVBoxLayout;

namespace fivrs::devices {
class DeviceMonitor;
class DevicesModel;
class JoystickPedal;
class PedalCalibrator;
}  // namespace fivrs::devices

namespace fivrs {

class PedalBox : public QWidget {
  Q_OBJECT
 public:
  explicit PedalBox(devices::DevicesModel* model, QWidget* parent = nullptr);

  // The monitor whose unused joysticks are listed (not owned; null: none listed).
  void setMonitor(devices::DeviceMonitor* monitor);

  // For tests: the "Use as pedal" buttons, in the order of the "not used" lines.
  QList<QPushButton*> useButtons() const { return useButtons_; }
  QList<QLabel*> unusedLabels() const { return unusedLabels_; }
  QComboBox* pedalChoice() const { return pedal_; }
  QSpinBox* axisBox() const { return axis_; }
  QProgressBar* liveBar() const { return live_; }
  QPushButton* captureRestButton() const { return captureRest_; }
  QPushButton* capturePressButton() const { return capturePress_; }
  QPushButton* stopUsingButton() const { return stopUsing_; }
  QLabel* stateLabel() const { return state_; }
  devices::PedalCalibrator* calibrator() const { return calibrator_; }
  // Reads the pedal and refreshes the bar and the text now (the box does it every 50 ms).
  void refreshLive();

 private:
  void listUnused();
  void listPedals();
  void choosePedal(int index);
  void capture(bool rest);

  devices::DevicesModel* model_;
  QPointer<devices::DeviceMonitor> monitor_;
  devices::PedalCalibrator* calibrator_;
  QList<QPointer<devices::JoystickPedal>> pedals_;
  QVBoxLayout* unusedLayout_;
  QList<QWidget*> unusedRows_;  // one per unused joystick: its label and button
  QList<QLabel*> unusedLabels_;
  QList<QPushButton*> useButtons_;
  QComboBox* pedal_;
  QSpinBox* axis_;
  QProgressBar* live_;
  QPushButton* captureRest_;
  QPushButton* capturePress_;
  QPushButton* stopUsing_;
  QWidget* calibration_;
  QLabel* state_;
  QLabel* error_;
  QTimer timer_;
};

}  // namespace fivrs
