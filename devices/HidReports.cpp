#include "HidReports.h"

#include <algorithm>
#include <cmath>

namespace fivrs::devices {
namespace {

int int16le(const uint8_t* p) { return static_cast<int16_t>(static_cast<uint16_t>(p[0] | (p[1] << 8))); }

double shaped(int raw, const SpaceMouseScaling& s) {
  if (!(s.fullScale > 0)) return 0.0;
  const double v = std::clamp(raw / s.fullScale, -1.0, 1.0);
  const double dz = std::clamp(s.deadZone, 0.0, 0.99);
  if (std::abs(v) <= dz) return 0.0;
  return (v > 0 ? v - dz : v + dz) / (1.0 - dz);
}

}  // namespace

int parseSpaceMouseReport(const uint8_t* d, std::size_t n, SpaceMouseRaw& raw) {
  if (!d || n < 2) return kSpaceMouseNone;
  switch (d[0]) {
    case 1: {
      if (n < 7) return kSpaceMouseNone;
      for (int i = 0; i < 3; ++i) raw.axes[static_cast<std::size_t>(i)] = int16le(d + 1 + 2 * i);
      if (n < 13) return kSpaceMouseTranslation;
      for (int i = 0; i < 3; ++i) raw.axes[static_cast<std::size_t>(3 + i)] = int16le(d + 7 + 2 * i);
      return kSpaceMouseTranslation | kSpaceMouseRotation;
    }
    case 2: {
      if (n < 7) return kSpaceMouseNone;
      for (int i = 0; i < 3; ++i) raw.axes[static_cast<std::size_t>(3 + i)] = int16le(d + 1 + 2 * i);
      return kSpaceMouseRotation;
    }
    case 3: {
      uint32_t mask = 0;
      for (std::size_t i = 1; i < n && i <= 4; ++i) mask |= static_cast<uint32_t>(d[i]) << (8 * (i - 1));
      raw.buttons = mask;
      return kSpaceMouseButtons;
    }
    default:
      return kSpaceMouseNone;  // LED, battery (0x17) and vendor reports
  }
}

void spaceMouseToMotion(const SpaceMouseRaw& raw, const SpaceMouseScaling& s, Vec3& t, Vec3& r) {
  auto a = [&](int i) { return shaped(raw.axes[static_cast<std::size_t>(i)], s); };
  auto sg = [&](int i) { return static_cast<double>(s.sign[static_cast<std::size_t>(i)]); };
  // (x, y, z)_motion = (x, -z, y)_device: a proper rotation, so it maps rotations alike.
  t = {sg(0) * a(0) * s.maxTranslationMmPerS, sg(1) * -a(2) * s.maxTranslationMmPerS,
       sg(2) * a(1) * s.maxTranslationMmPerS};
  r = {sg(3) * a(3) * s.maxRotationRadPerS, sg(4) * -a(5) * s.maxRotationRadPerS,
       sg(5) * a(4) * s.maxRotationRadPerS};
}

uint32_t parsePedalReport(PedalReportFormat format, const uint8_t* d, std::size_t n) {
  if (!d || n == 0) return 0;
  switch (format) {
    case PedalReportFormat::KeyboardSwitch: {
      std::size_t first = 0;
      if (n == 9) first = 1;  // report ID
      if (n == 8 || n == 9) {
        bool down = d[first] != 0;  // modifiers
        for (std::size_t i = first + 2; i < n; ++i) down = down || d[i] != 0;
        return down ? 1u : 0u;
      }
      for (std::size_t i = 0; i < n; ++i)
        if (d[i] != 0) return 1u;
      return 0u;
    }
    case PedalReportFormat::InfinityBitmask: {
      const uint32_t mask = d[0] | (n > 1 ? static_cast<uint32_t>(d[1]) << 8 : 0u);
      return mask & 0x7u;
    }
  }
  return 0;
}

}  // namespace fivrs::devices
