#pragma once
// A USB foot pedal through the Linux joystick API (/dev/input/jsN), as FIVRS uses it: one axis
// is the drill speed, buttons are the clutch and burr changes. The reader works on any file
// descriptor that delivers struct js_event (a FIFO or socketpair in the tests): end of file,
// ENODEV or a hang-up means the pedal is gone.
#include <QByteArray>
#include <QString>

#include "InputDevice.h"

namespace fivrs::devices {

// Raw axis values (-32767..32767) at rest and fully pressed; invert swaps them for pedals that
// read high at rest.
struct JoystickCalibration {
  int rawReleased = -32767;
  int rawPressed = 32767;
  bool invert = false;
};

// Raw axis -> pedal depth 0..1 (clamped; a degenerate calibration reads 0).
double joystickAxisToPedal(int raw, const JoystickCalibration& calibration);

struct JoystickMapping {
  int speedAxis = 0;           // -1: no axis (a switch pedal)
  JoystickCalibration calibration;
  int switchButton = -1;       // a button that means "pressed fully" (-1: none)
  int clutchButton = 0;
  int burrNextButton = 1;
  int burrPreviousButton = 2;
};

class JoystickPedal : public InputDevice {
  Q_OBJECT
 public:
  // Opens `path` (O_RDONLY | O_NONBLOCK); a failure leaves the device in Error with the reason.
  explicit JoystickPedal(const QString& path, const JoystickMapping& mapping = {}, QObject* parent = nullptr);
  // Takes ownership of an open descriptor (made non-blocking here).
  JoystickPedal(int fd, const QString& name, const JoystickMapping& mapping = {}, QObject* parent = nullptr);
  ~JoystickPedal() override;

  void setMapping(const JoystickMapping& mapping);
  const JoystickMapping& mapping() const { return mapping_; }
  const QString& path() const { return path_; }
  // The driver's name for the joystick (JSIOCGNAME); empty for a FIFO, a socket or an unopened node.
  const QString& driverName() const { return driverName_; }
  int rawAxis() const { return rawAxis_; }

  void poll() override;
  QString detail() const override;
  void markDisconnected(const QString& reason) override;
  bool reconnect(const QString& path) override;

 private:
  bool openPath();
  void closeFd();
  void handleEvent(uint8_t type, uint8_t number, int16_t value);
  void updatePedal();

  QString path_;
  QString driverName_;
  JoystickMapping mapping_;
  int fd_ = -1;
  QByteArray pending_;  // a partial js_event from the last read
  int rawAxis_ = 0;
  bool axisSeen_ = false;
  bool switchDown_ = false;
};

}  // namespace fivrs::devices
