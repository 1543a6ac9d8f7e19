#include "SimulationOutput.h"

namespace fivrs::sim {

const char* simEventKindName(SimEventKind kind) {
  switch (kind) {
    case SimEventKind::DrillOn: return "drill_on";
    case SimEventKind::DrillOff: return "drill_off";
    case SimEventKind::BurrChange: return "burr_change";
    case SimEventKind::WarningEnter: return "warning_enter";
    case SimEventKind::WarningLeave: return "warning_leave";
    case SimEventKind::CriticalViolation: return "critical_violation";
    case SimEventKind::StrokeUndone: return "stroke_undone";
    case SimEventKind::Reset: return "reset";
    case SimEventKind::DeviceDisconnected: return "device_disconnected";
    case SimEventKind::DeviceConnected: return "device_connected";
    case SimEventKind::ClutchOn: return "clutch_on";
    case SimEventKind::ClutchOff: return "clutch_off";
    case SimEventKind::EyeCalibrationStart: return "eye_calibration_start";
    case SimEventKind::EyeCalibrationResult: return "eye_calibration_result";
    case SimEventKind::EyeTrackerConnected: return "eye_tracker_connected";
    case SimEventKind::EyeTrackerLost: return "eye_tracker_lost";
    case SimEventKind::EyeCalibrationSent: return "eye_calibration_sent";
    case SimEventKind::EyeCalibrationFailed: return "eye_calibration_failed";
    case SimEventKind::IrrigationOn: return "irrigation_on";
    case SimEventKind::IrrigationOff: return "irrigation_off";
    case SimEventKind::HeatWarningEnter: return "heat_warning_enter";
    case SimEventKind::HeatWarningLeave: return "heat_warning_leave";
  }
  return "unknown";
}

}  // namespace fivrs::sim
