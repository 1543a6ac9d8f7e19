#include "OpenHapticsApi.h"

namespace fivrs::devices {
namespace {

const char* errorName(hd::HDerror code) {
  using namespace hd;
  switch (code) {
    case HD_SUCCESS: return "HD_SUCCESS";
    case HD_INVALID_ENUM: return "HD_INVALID_ENUM";
    case HD_INVALID_VALUE: return "HD_INVALID_VALUE";
    case HD_INVALID_OPERATION: return "HD_INVALID_OPERATION";
    case HD_INVALID_INPUT_TYPE: return "HD_INVALID_INPUT_TYPE";
    case HD_BAD_HANDLE: return "HD_BAD_HANDLE";
    case HD_WARM_MOTORS: return "HD_WARM_MOTORS";
    case HD_EXCEEDED_MAX_FORCE: return "HD_EXCEEDED_MAX_FORCE";
    case HD_EXCEEDED_MAX_FORCE_IMPULSE: return "HD_EXCEEDED_MAX_FORCE_IMPULSE";
    case HD_EXCEEDED_MAX_VELOCITY: return "HD_EXCEEDED_MAX_VELOCITY";
    case HD_FORCE_ERROR: return "HD_FORCE_ERROR";
    case HD_DEVICE_FAULT: return "HD_DEVICE_FAULT";
    case HD_DEVICE_ALREADY_INITIATED: return "HD_DEVICE_ALREADY_INITIATED";
    case HD_COMM_ERROR: return "HD_COMM_ERROR";
    case HD_COMM_CONFIG_ERROR: return "HD_COMM_CONFIG_ERROR";
    case HD_TIMER_ERROR: return "HD_TIMER_ERROR";
    case HD_ILLEGAL_BEGIN: return "HD_ILLEGAL_BEGIN";
    case HD_ILLEGAL_END: return "HD_ILLEGAL_END";
    case HD_FRAME_ERROR: return "HD_FRAME_ERROR";
    case HD_INVALID_PRIORITY: return "HD_INVALID_PRIORITY";
    case HD_SCHEDULER_FULL: return "HD_SCHEDULER_FULL";
    case HD_INVALID_LICENSE: return "HD_INVALID_LICENSE";
  }
  return "HD error";
}

}  // namespace

std::shared_ptr<const OpenHapticsApi> OpenHapticsApi::load(const QString& path, QString* error) {
  auto lib = VendorLibrary::load(path, QStringLiteral("OpenHaptics"), kEnvironmentVariable, error);
  if (!lib) return nullptr;
  auto api = std::make_shared<OpenHapticsApi>();
  const bool ok = lib->resolve("hdInitDevice", api->hdInitDevice, error) &&
                  lib->resolve("hdDisableDevice", api->hdDisableDevice, error) &&
                  lib->resolve("hdBeginFrame", api->hdBeginFrame, error) &&
                  lib->resolve("hdEndFrame", api->hdEndFrame, error) &&
                  lib->resolve("hdGetError", api->hdGetError, error) &&
                  lib->resolve("hdEnable", api->hdEnable, error) &&
                  lib->resolve("hdGetDoublev", api->hdGetDoublev, error) &&
                  lib->resolve("hdGetIntegerv", api->hdGetIntegerv, error) &&
                  lib->resolve("hdSetDoublev", api->hdSetDoublev, error) &&
                  lib->resolve("hdStartScheduler", api->hdStartScheduler, error) &&
                  lib->resolve("hdStopScheduler", api->hdStopScheduler, error) &&
                  lib->resolve("hdScheduleAsynchronous", api->hdScheduleAsynchronous, error) &&
                  lib->resolve("hdUnschedule", api->hdUnschedule, error);
  if (!ok) return nullptr;
  lib->resolveOptional("hdGetErrorString", api->hdGetErrorString);
  lib->resolveOptional("hdGetString", api->hdGetString);
  lib->resolveOptional("hdCheckCalibration", api->hdCheckCalibration);
  lib->resolveOptional("hdUpdateCalibration", api->hdUpdateCalibration);
  api->library = std::move(lib);
  return api;
}

QString OpenHapticsApi::describe(const hd::HDErrorInfo& e) const {
  QString s = QStringLiteral("%1 (0x%2)").arg(QLatin1String(errorName(e.errorCode))).arg(e.errorCode, 4, 16, QLatin1Char('0'));
  if (hdGetErrorString)
    if (const char* text = hdGetErrorString(e.errorCode); text && *text) s += QStringLiteral(": ") + QString::fromLocal8Bit(text);
  return s;
}

}  // namespace fivrs::devices
