#include "EventText.h"

#include <cmath>
#include <cstdio>

namespace fivrs::recording {

std::string eventValueText(const sim::SimEvent& e, const RecordingMetadata& meta) {
  using K = sim::SimEventKind;
  switch (e.kind) {
    case K::WarningEnter:
    case K::WarningLeave:
    case K::CriticalViolation:
    case K::HeatWarningEnter:
    case K::HeatWarningLeave: {
      const std::string name = meta.segmentName(e.segmentIndex);
      if (!name.empty()) return name;
      return e.segmentIndex < 0 ? std::string() : "segment " + std::to_string(e.segmentIndex);
    }
    case K::BurrChange: return sim::burrLabel(e.burr);
    case K::EyeCalibrationResult: {
      char text[32];
      std::snprintf(text, sizeof text, "%.2f deg", e.value);
      return text;
    }
    case K::EyeCalibrationSent: return std::to_string(static_cast<long long>(std::llround(e.value))) + " reference points";
    case K::EyeCalibrationFailed: {
      static const char* const why[] = {"unknown", "refused by the tracker", "no answer from the tracker",
                                        "too few confident pupil samples", "the tracker's fit failed",
                                        "tracker not connected"};
      const long long code = std::llround(e.value);
      return why[code >= 1 && code <= 5 ? code : 0];
    }
    case K::StrokeUndone:
    case K::Reset: return std::to_string(static_cast<long long>(std::llround(e.value)));
    default: return {};
  }
}

}  // namespace fivrs::recording
