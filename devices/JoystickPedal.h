#pragma once
// A USB foot pedal through the Linux joystick API (/dev/input/jsN), as FIVRS uses it: one axis
// is the drill speed, buttons are the clutch and burr changes. The reader works on any file
// descriptor that delivers struct js_event (a FIFO or socketpair in the tests): end of file,
// ENODEV or a hang-up means the pedal is gone.
// Safety: the speed axis counts only once it has been seen at rest (within kRestTolerance of the
// calibrated "released"); until then the pedal reads 0 and says why in notArmedReason(). A gamepad
// stick centred at 50 %, or a pedal whose axis is inverted and not yet calibrated, never runs the drill.
#include <QByteArray>
#include <QString>
#include <array>

#include "InputDevice.h"
#include "JoystickIds.h"

namespace fivrs::devices {

// Raw axis values (-32767..32767) at rest and fully pressed. A pedal that reads high at rest
// (an inverted axis) simply has rawReleased > rawPressed.
struct JoystickCalibration {
  int rawReleased = -32767;
  int rawPressed = 32767;
  bool isInverted() const { return rawReleased > rawPressed; }
  bool operator==(const JoystickCalibration& o) const { return rawReleased == o.rawReleased && rawPressed == o.rawPressed; }
};

// Raw axis -> pedal depth 0..1 (clamped; a degenerate calibration reads 0).
double joystickAxisToPedal(int raw, const JoystickCalibration& calibration);

// How close to "released" (depth 0..1) the axis must come before the pedal arms.
constexpr double kRestTolerance = 0.05;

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

  // A new axis or calibration must see the pedal at rest again before it arms.
  void setMapping(const JoystickMapping& mapping);
  const JoystickMapping& mapping() const { return mapping_; }
  const QString& path() const { return path_; }
  // The driver's name for the joystick (JSIOCGNAME); empty for a FIFO, a socket or an unopened node.
  const QString& driverName() const { return driverName_; }
  // Name and USB IDs from sysfs, set by the device monitor (empty for a pedal made from a descriptor).
  // Without a driver name (JSIOCGNAME), sysfs' name is shown.
  void setIdentity(const JoystickIdentity& identity);
  const JoystickIdentity& identity() const { return identity_; }
  // The speed axis' raw value (0 until it reported), and any axis' (for calibration).
  int rawAxis() const { return rawAxis(mapping_.speedAxis); }
  int rawAxis(int axis) const;
  bool axisSeen(int axis) const;
  int axisCount() const { return axisCount_; }  // highest axis number reported + 1
  // The speed axis has been seen at rest since the pedal opened (or was calibrated): it may arm.
  bool restSeen() const { return restSeen_; }
  QString notArmedReason() const override;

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
  JoystickIdentity identity_;
  JoystickMapping mapping_;
  int fd_ = -1;
  QByteArray pending_;  // a partial js_event from the last read
  // js_event.number is 8 bits; the kernel reports at most ABS_CNT (64) axes.
  static constexpr int kMaxAxes = 64;
  std::array<int, kMaxAxes> axes_{};
  std::array<bool, kMaxAxes> axesSeen_{};
  int axisCount_ = 0;
  bool restSeen_ = false;
  bool switchDown_ = false;
};

}  // namespace fivrs::devices
