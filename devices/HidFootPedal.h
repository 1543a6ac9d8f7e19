#pragma once
// A USB foot pedal read through hidapi (switch pedals: PCsensor, iKKEGOL, VEC Infinity). Which
// pedal does what is a bit-mask map; a switch pedal's "drill" pedal reads 1 when down.
// Keyboard-style pedals also type their key into the focused window (hidraw reads alongside
// the kernel's keyboard driver); program them to an unused key (footswitch -k f13).
#include "HidInputDevice.h"

namespace fivrs::devices {

struct PedalButtonMap {
  uint32_t drillMask = 1;
  uint32_t clutchMask = 0;
  uint32_t burrNextMask = 0;
  uint32_t burrPreviousMask = 0;
};

// Keyboard pedals: the pedal runs the drill. Infinity (three pedals): left clutch, middle drill,
// right next burr.
PedalButtonMap defaultPedalButtons(PedalReportFormat format);

class HidFootPedal : public HidInputDevice {
  Q_OBJECT
 public:
  HidFootPedal(const HidDeviceInfo& info, PedalReportFormat format, const QString& name, QObject* parent = nullptr);

  void setButtonMap(const PedalButtonMap& map) { map_ = map; }
  const PedalButtonMap& buttonMap() const { return map_; }
  QString detail() const override;

 protected:
  void handleReport(const uint8_t* data, std::size_t size) override;
  void resetReports() override { lastMask_ = 0; }

 private:
  PedalReportFormat format_;
  PedalButtonMap map_;
  uint32_t lastMask_ = 0;
};

}  // namespace fivrs::devices
