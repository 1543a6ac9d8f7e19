#include "ForceDimensionApi.h"

namespace fivrs::devices {
namespace {

const char* errorName(int code) {
  using namespace dhd;
  switch (code) {
    case DHD_NO_ERROR: return "DHD_NO_ERROR";
    case DHD_ERROR: return "DHD_ERROR";
    case DHD_ERROR_COM: return "DHD_ERROR_COM";
    case DHD_ERROR_DHC_BUSY: return "DHD_ERROR_DHC_BUSY";
    case DHD_ERROR_NO_DRIVER_FOUND: return "DHD_ERROR_NO_DRIVER_FOUND";
    case DHD_ERROR_NO_DEVICE_FOUND: return "DHD_ERROR_NO_DEVICE_FOUND";
    case DHD_ERROR_NOT_AVAILABLE: return "DHD_ERROR_NOT_AVAILABLE";
    case DHD_ERROR_TIMEOUT: return "DHD_ERROR_TIMEOUT";
    case DHD_ERROR_GEOMETRY: return "DHD_ERROR_GEOMETRY";
    case DHD_ERROR_EXPERT_MODE_DISABLED: return "DHD_ERROR_EXPERT_MODE_DISABLED";
    case DHD_ERROR_NOT_IMPLEMENTED: return "DHD_ERROR_NOT_IMPLEMENTED";
    case DHD_ERROR_OUT_OF_MEMORY: return "DHD_ERROR_OUT_OF_MEMORY";
    case DHD_ERROR_DEVICE_NOT_READY: return "DHD_ERROR_DEVICE_NOT_READY";
    case DHD_ERROR_FILE_NOT_FOUND: return "DHD_ERROR_FILE_NOT_FOUND";
    case DHD_ERROR_CONFIGURATION: return "DHD_ERROR_CONFIGURATION";
    case DHD_ERROR_INVALID_INDEX: return "DHD_ERROR_INVALID_INDEX";
    case DHD_ERROR_DEPRECATED: return "DHD_ERROR_DEPRECATED";
    case DHD_ERROR_NULL_ARGUMENT: return "DHD_ERROR_NULL_ARGUMENT";
    case DHD_ERROR_REDUNDANT_FAIL: return "DHD_ERROR_REDUNDANT_FAIL";
    case DHD_ERROR_NOT_ENABLED: return "DHD_ERROR_NOT_ENABLED";
    case DHD_ERROR_DEVICE_IN_USE: return "DHD_ERROR_DEVICE_IN_USE";
  }
  return "DHD error";
}

}  // namespace

std::shared_ptr<const ForceDimensionApi> ForceDimensionApi::load(const QString& path, QString* error) {
  auto lib = VendorLibrary::load(path, QStringLiteral("Force Dimension DHD"), kEnvironmentVariable, error);
  if (!lib) return nullptr;
  auto api = std::make_shared<ForceDimensionApi>();
  const bool ok = lib->resolve("dhdOpen", api->dhdOpen, error) && lib->resolve("dhdClose", api->dhdClose, error) &&
                  lib->resolve("dhdGetDeviceID", api->dhdGetDeviceID, error) &&
                  lib->resolve("dhdGetSystemType", api->dhdGetSystemType, error) &&
                  lib->resolve("dhdEnableForce", api->dhdEnableForce, error) &&
                  lib->resolve("dhdGetPosition", api->dhdGetPosition, error) &&
                  lib->resolve("dhdGetOrientationFrame", api->dhdGetOrientationFrame, error) &&
                  lib->resolve("dhdGetButtonMask", api->dhdGetButtonMask, error) &&
                  lib->resolve("dhdSetForce", api->dhdSetForce, error) &&
                  lib->resolve("dhdErrorGetLastStr", api->dhdErrorGetLastStr, error);
  if (!ok) return nullptr;
  lib->resolveOptional("dhdGetSystemName", api->dhdGetSystemName);
  lib->resolveOptional("dhdErrorGetLast", api->dhdErrorGetLast);
  lib->resolveOptional("dhdErrnoLocation", api->dhdErrnoLocation);
  api->library = std::move(lib);
  return api;
}

int ForceDimensionApi::lastError() const {
  if (dhdErrorGetLast) return dhdErrorGetLast();
  if (dhdErrnoLocation)
    if (const int* e = dhdErrnoLocation()) return *e;
  return dhd::DHD_ERROR;
}

QString ForceDimensionApi::describeLastError() const {
  const int code = lastError();
  QString s = QStringLiteral("%1 (%2)").arg(QLatin1String(errorName(code))).arg(code);
  if (const char* text = dhdErrorGetLastStr(); text && *text) s += QStringLiteral(": ") + QString::fromLocal8Bit(text);
  return s;
}

}  // namespace fivrs::devices
