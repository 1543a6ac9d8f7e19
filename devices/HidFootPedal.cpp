#include "HidFootPedal.h"

namespace fivrs::devices {

PedalButtonMap defaultPedalButtons(PedalReportFormat format) {
  PedalButtonMap m;
  if (format == PedalReportFormat::InfinityBitmask) {
    m.clutchMask = 1;
    m.drillMask = 2;
    m.burrNextMask = 4;
  }
  return m;
}

HidFootPedal::HidFootPedal(const HidDeviceInfo& info, PedalReportFormat format, const QString& name, QObject* parent)
    : HidInputDevice(info, DeviceKind::FootPedal, kPedal | kClutch, name, parent), format_(format),
      map_(defaultPedalButtons(format)) {}

void HidFootPedal::handleReport(const uint8_t* data, std::size_t size) {
  if (!isConnected()) return;
  const uint32_t mask = parsePedalReport(format_, data, size);
  const uint32_t pressed = mask & ~lastMask_;
  lastMask_ = mask;
  InputState& in = mutableInput();
  in.pedal = (mask & map_.drillMask) ? 1.0 : 0.0;
  in.clutch = (mask & map_.clutchMask) != 0;
  if (pressed & map_.burrNextMask) requestAction(DeviceAction::BurrNext);
  if (pressed & map_.burrPreviousMask) requestAction(DeviceAction::BurrPrevious);
}

QString HidFootPedal::detail() const {
  QString s = input().pedal > 0 ? tr("pressed") : tr("released");
  if (input().clutch) s += tr(", clutch");
  return s;
}

}  // namespace fivrs::devices
