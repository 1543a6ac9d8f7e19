#pragma once
// The haptic workspace in the Devices dock: for the connected haptic device, the motion scale and
// how far its workspace is turned about the patient's vertical (where the surgeon stands at the
// table), on top of the mapping that suits the device's axes. Apply and save uses it at once (the
// stylus re-anchors where the drill is) and keeps it for that kind of device
// (devices::HapticWorkspaceSettings in QSettings).
#include <QPointer>
#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace fivrs::devices {
class DevicesModel;
class HapticDevice;
class InputMixer;
}  // namespace fivrs::devices

namespace fivrs {

class HapticWorkspaceBox : public QWidget {
  Q_OBJECT
 public:
  HapticWorkspaceBox(devices::DevicesModel* model, devices::InputMixer* mixer, QWidget* parent = nullptr);

  QDoubleSpinBox* scaleBox() const { return scale_; }
  QSpinBox* turnBox() const { return turn_; }
  QPushButton* applyButton() const { return apply_; }
  devices::HapticDevice* device() const;  // the haptic device shown, or null

  void apply();

 private:
  void findDevice();
  void showMapping();

  devices::DevicesModel* model_;
  devices::InputMixer* mixer_;
  QPointer<devices::HapticDevice> device_;
  QLabel* title_;
  QDoubleSpinBox* scale_;
  QSpinBox* turn_;
  QPushButton* apply_;
};

}  // namespace fivrs
