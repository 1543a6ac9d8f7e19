#pragma once
// The Devices dock: every input device with its status, the drill's safety status line (which
// says when a pedal or haptic device went away), the joystick pedals (unused joysticks to assign,
// calibration: PedalBox), the haptic device's workspace, and a drill
// toggle button for machines without a pedal. A thin view on devices::DevicesModel and devices::InputMixer.
#include <QWidget>

class QLabel;
class QPushButton;
class QTableView;

namespace fivrs::devices {
class DeviceMonitor;
class DevicesModel;
class InputMixer;
}  // namespace fivrs::devices

namespace fivrs {

class HapticWorkspaceBox;
class PedalBox;

class DevicesPanel : public QWidget {
  Q_OBJECT
 public:
  // Neither is owned; the mixer may be null (no drilling session yet).
  DevicesPanel(devices::DevicesModel* model, devices::InputMixer* mixer, QWidget* parent = nullptr);

  // "libusb hotplug" / "polling every 1 s (...)", from DeviceMonitor::backendChanged.
  void setBackendText(const QString& text);
  // One line per haptic back-end (DeviceMonitor::hapticStatusChanged): its device, or why none.
  void setHapticStatus(const QStringList& lines);
  QLabel* hapticStatusLabel() const { return haptic_; }
  // The monitor whose unused joysticks the pedal box lists (not owned).
  void setMonitor(devices::DeviceMonitor* monitor);
  PedalBox* pedals() const { return pedals_; }

  QTableView* table() const { return table_; }
  QLabel* statusLabel() const { return status_; }
  QPushButton* drillButton() const { return drillButton_; }
  HapticWorkspaceBox* hapticWorkspace() const { return workspace_; }

 private:
  void refreshDrillState();

  devices::InputMixer* mixer_;
  QTableView* table_;
  QLabel* status_;
  QLabel* backend_;
  QLabel* haptic_;
  QPushButton* drillButton_;
  HapticWorkspaceBox* workspace_;
  PedalBox* pedals_;
};

}  // namespace fivrs
