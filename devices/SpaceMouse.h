#pragma once
// A 3Dconnexion SpaceMouse through hidapi: 6D velocity for the drill's goal or for the camera
// (a setting), button 1 = clutch (hold), button 2 = next burr by default.
#include "HidInputDevice.h"
#include "HidReports.h"

namespace fivrs::devices {

struct SpaceMouseButtonMap {
  uint32_t clutchMask = 1;
  uint32_t burrNextMask = 2;
  uint32_t burrPreviousMask = 0;
  uint32_t drillToggleMask = 0;
};

class SpaceMouse : public HidInputDevice {
  Q_OBJECT
 public:
  SpaceMouse(const HidDeviceInfo& info, const QString& name, QObject* parent = nullptr);

  void setMode(MotionTarget mode);
  MotionTarget mode() const { return input().motionTarget; }
  void setScaling(const SpaceMouseScaling& scaling);
  const SpaceMouseScaling& scaling() const { return scaling_; }
  void setButtonMap(const SpaceMouseButtonMap& map) { map_ = map; }
  const SpaceMouseRaw& raw() const { return raw_; }
  QString detail() const override;

 protected:
  void handleReport(const uint8_t* data, std::size_t size) override;
  void resetReports() override { raw_ = {}; }

 private:
  void updateMotion();

  SpaceMouseScaling scaling_;
  SpaceMouseButtonMap map_;
  SpaceMouseRaw raw_;
};

}  // namespace fivrs::devices
