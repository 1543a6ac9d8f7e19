#pragma once
// Our own minimal declarations of the OpenHaptics HD API (3D Systems Touch, Touch X, Phantom
// Premium/Omni), so the build needs no SDK. Types, signatures and constant values are those of the
// vendor's public headers HD/hdDefines.h, HD/hdDevice.h and HD/hdScheduler.h (OpenHaptics 3.x, as
// shipped in the SDK and reproduced by open projects that use it, e.g. CHAI3D's and ROS drivers);
// only what OpenHapticsDevice calls is declared. The functions are resolved from libHD.so at run
// time (OpenHapticsApi::load). Private to devices/.
#include <memory>

#include "VendorLibrary.h"

namespace fivrs::devices::hd {

using HDuint = unsigned int;
using HDboolean = unsigned char;
using HDulong = unsigned long;
using HDushort = unsigned short;
using HDint = int;
using HDdouble = double;
using HDerror = unsigned int;
using HDenum = unsigned int;
using HDstring = const char*;
using HHD = unsigned int;
using HDCallbackCode = unsigned int;
using HDSchedulerHandle = unsigned long;
using HDSchedulerCallback = HDCallbackCode (*)(void* userData);

struct HDErrorInfo {
  HDerror errorCode;      // the HD_ error code
  int internalErrorCode;  // the device's own code
  HHD hHD;                // the device the error came from
};

// hdDefines.h
constexpr HDerror HD_SUCCESS = 0x0000;
constexpr HDerror HD_INVALID_ENUM = 0x0100;
constexpr HDerror HD_INVALID_VALUE = 0x0101;
constexpr HDerror HD_INVALID_OPERATION = 0x0102;
constexpr HDerror HD_INVALID_INPUT_TYPE = 0x0103;
constexpr HDerror HD_BAD_HANDLE = 0x0104;
constexpr HDerror HD_WARM_MOTORS = 0x0200;
constexpr HDerror HD_EXCEEDED_MAX_FORCE = 0x0201;
constexpr HDerror HD_EXCEEDED_MAX_FORCE_IMPULSE = 0x0202;
constexpr HDerror HD_EXCEEDED_MAX_VELOCITY = 0x0203;
constexpr HDerror HD_FORCE_ERROR = 0x0204;
constexpr HDerror HD_DEVICE_FAULT = 0x0300;
constexpr HDerror HD_DEVICE_ALREADY_INITIATED = 0x0301;
constexpr HDerror HD_COMM_ERROR = 0x0302;
constexpr HDerror HD_COMM_CONFIG_ERROR = 0x0303;
constexpr HDerror HD_TIMER_ERROR = 0x0304;
constexpr HDerror HD_ILLEGAL_BEGIN = 0x0400;
constexpr HDerror HD_ILLEGAL_END = 0x0401;
constexpr HDerror HD_FRAME_ERROR = 0x0402;
constexpr HDerror HD_INVALID_PRIORITY = 0x0500;
constexpr HDerror HD_SCHEDULER_FULL = 0x0501;
constexpr HDerror HD_INVALID_LICENSE = 0x0600;

constexpr HDenum HD_CURRENT_BUTTONS = 0x2000;
constexpr HDenum HD_CURRENT_POSITION = 0x2050;     // 3 doubles, mm
constexpr HDenum HD_CURRENT_TRANSFORM = 0x2052;    // 16 doubles, column-major, translation in mm
constexpr HDenum HD_DEVICE_MODEL_TYPE = 0x2501;    // string
constexpr HDenum HD_DEVICE_SERIAL_NUMBER = 0x2504; // string
constexpr HDenum HD_CALIBRATION_STYLE = 0x2555;    // int, a mask of HD_CALIBRATION_*
constexpr HDenum HD_NOMINAL_MAX_STIFFNESS = 0x2602;  // double, N/mm
constexpr HDenum HD_NOMINAL_MAX_FORCE = 0x2603;      // double, N
constexpr HDenum HD_CURRENT_FORCE = 0x2700;          // 3 doubles, N
constexpr HDenum HD_FORCE_OUTPUT = 0x4000;

constexpr HDushort HD_MAX_SCHEDULER_PRIORITY = 0xFFFF;  // USHRT_MAX
constexpr HDCallbackCode HD_CALLBACK_DONE = 0;
constexpr HDCallbackCode HD_CALLBACK_CONTINUE = 1;
constexpr HDenum HD_CALIBRATION_OK = 0x5000;
constexpr HDenum HD_CALIBRATION_NEEDS_UPDATE = 0x5001;
constexpr HDenum HD_CALIBRATION_NEEDS_MANUAL_INPUT = 0x5002;
constexpr HDenum HD_CALIBRATION_ENCODER_RESET = 1 << 0;
constexpr HDenum HD_CALIBRATION_AUTO = 1 << 1;
constexpr HDenum HD_CALIBRATION_INKWELL = 1 << 2;
constexpr HDuint HD_DEVICE_BUTTON_1 = 1 << 0;
constexpr HDuint HD_DEVICE_BUTTON_2 = 1 << 1;
constexpr HHD HD_INVALID_HANDLE = 0xFFFFFFFF;
constexpr HDstring HD_DEFAULT_DEVICE = nullptr;

}  // namespace fivrs::devices::hd

namespace fivrs::devices {

// The HD functions OpenHapticsDevice uses, resolved from the loaded library.
struct OpenHapticsApi {
  hd::HHD (*hdInitDevice)(hd::HDstring configName) = nullptr;
  void (*hdDisableDevice)(hd::HHD) = nullptr;
  void (*hdBeginFrame)(hd::HHD) = nullptr;
  void (*hdEndFrame)(hd::HHD) = nullptr;
  hd::HDErrorInfo (*hdGetError)() = nullptr;
  hd::HDstring (*hdGetErrorString)(hd::HDerror) = nullptr;  // optional
  void (*hdEnable)(hd::HDenum) = nullptr;
  void (*hdGetDoublev)(hd::HDenum, hd::HDdouble*) = nullptr;
  void (*hdGetIntegerv)(hd::HDenum, hd::HDint*) = nullptr;
  hd::HDstring (*hdGetString)(hd::HDenum) = nullptr;  // optional
  void (*hdSetDoublev)(hd::HDenum, const hd::HDdouble*) = nullptr;
  hd::HDenum (*hdCheckCalibration)() = nullptr;      // optional
  void (*hdUpdateCalibration)(hd::HDenum) = nullptr;  // optional
  void (*hdStartScheduler)() = nullptr;
  void (*hdStopScheduler)() = nullptr;
  hd::HDSchedulerHandle (*hdScheduleAsynchronous)(hd::HDSchedulerCallback, void*, hd::HDushort) = nullptr;
  void (*hdUnschedule)(hd::HDSchedulerHandle) = nullptr;

  std::shared_ptr<VendorLibrary> library;  // keeps the functions valid

  static constexpr const char* kEnvironmentVariable = "FIVRS_HD_LIBRARY";
  static constexpr const char* kDefaultLibrary = "libHD.so";
  // Loads the library at `path` and every function above; null with *error when either fails.
  static std::shared_ptr<const OpenHapticsApi> load(const QString& path, QString* error);
  // "HD_COMM_ERROR (0x0302): <the library's own description>".
  QString describe(const hd::HDErrorInfo& error) const;
};

}  // namespace fivrs::devices
