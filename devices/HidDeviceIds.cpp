#include "HidDeviceIds.h"

#include <array>

namespace fivrs::devices {
namespace {

constexpr uint16_t kLogitech = 0x046d;   // 3Dconnexion's devices before 2011
constexpr uint16_t k3Dconnexion = 0x256f;
constexpr uint16_t kUsageGenericDesktop = 0x01;
constexpr uint16_t kUsageKeyboard = 0x06;
constexpr uint16_t kUsageMultiAxis = 0x08;

constexpr std::array<KnownHidDevice, 19> kKnown{{
    {kLogitech, 0xc603, DeviceKind::SpaceMouse, {}, "SpaceMouse Plus XT"},
    {kLogitech, 0xc605, DeviceKind::SpaceMouse, {}, "CADman"},
    {kLogitech, 0xc606, DeviceKind::SpaceMouse, {}, "SpaceMouse Classic"},
    {kLogitech, 0xc621, DeviceKind::SpaceMouse, {}, "SpaceBall 5000"},
    {kLogitech, 0xc623, DeviceKind::SpaceMouse, {}, "SpaceTraveler"},
    {kLogitech, 0xc625, DeviceKind::SpaceMouse, {}, "SpacePilot"},
    {kLogitech, 0xc626, DeviceKind::SpaceMouse, {}, "SpaceNavigator"},
    {kLogitech, 0xc627, DeviceKind::SpaceMouse, {}, "SpaceExplorer"},
    {kLogitech, 0xc628, DeviceKind::SpaceMouse, {}, "SpaceNavigator for Notebooks"},
    {kLogitech, 0xc629, DeviceKind::SpaceMouse, {}, "SpacePilot Pro"},
    {kLogitech, 0xc62b, DeviceKind::SpaceMouse, {}, "SpaceMouse Pro"},
    {k3Dconnexion, 0, DeviceKind::SpaceMouse, {}, "3Dconnexion SpaceMouse"},
    {0x0c45, 0x7403, DeviceKind::FootPedal, PedalReportFormat::KeyboardSwitch, "PCsensor FootSwitch"},
    {0x0c45, 0x7404, DeviceKind::FootPedal, PedalReportFormat::KeyboardSwitch, "PCsensor FootSwitch"},
    {0x413d, 0x2107, DeviceKind::FootPedal, PedalReportFormat::KeyboardSwitch, "PCsensor FootSwitch"},
    {0x3553, 0xb001, DeviceKind::FootPedal, PedalReportFormat::KeyboardSwitch, "PCsensor FootSwitch"},
    {0x1a86, 0xe026, DeviceKind::FootPedal, PedalReportFormat::KeyboardSwitch, "iKKEGOL foot pedal"},
    {0x1a86, 0xe02d, DeviceKind::FootPedal, PedalReportFormat::KeyboardSwitch, "iKKEGOL foot pedal"},
    {0x05f3, 0x00ff, DeviceKind::FootPedal, PedalReportFormat::InfinityBitmask, "VEC Infinity foot pedal"},
}};

}  // namespace

std::optional<KnownHidDevice> findKnownHidDevice(uint16_t vid, uint16_t pid, HidUsage usage, int interfaceNumber) {
  std::optional<KnownHidDevice> hit;
  for (const KnownHidDevice& k : kKnown)
    if (!hit && k.vendorId == vid && (k.productId == 0 || k.productId == pid)) hit = k;
  if (!hit) return std::nullopt;
  const bool usageKnown = usage.page != 0;
  if (hit->kind == DeviceKind::SpaceMouse && hit->productId == 0 && usageKnown &&
      !(usage.page == kUsageGenericDesktop && usage.usage == kUsageMultiAxis))
    return std::nullopt;  // a 3Dconnexion mouse or keyboard, not a 6D device
  if (hit->kind == DeviceKind::FootPedal && hit->pedalFormat == PedalReportFormat::KeyboardSwitch) {
    if (usageKnown ? !(usage.page == kUsageGenericDesktop && usage.usage == kUsageKeyboard) : interfaceNumber > 0)
      return std::nullopt;  // its mouse/vendor interface: one pedal, one device
  }
  return hit;
}

}  // namespace fivrs::devices
