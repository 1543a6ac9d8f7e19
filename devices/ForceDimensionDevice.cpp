#include "ForceDimensionDevice.h"

#include <chrono>
#include <cmath>

#include "sim/streams/PoseGlm.h"

namespace fivrs::devices {
namespace {

using namespace dhd;

HapticFault classify(int code) {
  switch (code) {
    case DHD_ERROR_COM:
    case DHD_ERROR_TIMEOUT:
    case DHD_ERROR_NO_DEVICE_FOUND:
    case DHD_ERROR_NO_DRIVER_FOUND:
    case DHD_ERROR_DHC_BUSY: return HapticFault::CommunicationLost;
    // The device answers but is not ready to render: on the delta/omega/sigma family this is a
    // device that has not been initialised (calibrated) since power-up.
    case DHD_ERROR_DEVICE_NOT_READY: return HapticFault::NotCalibrated;
    case DHD_ERROR_REDUNDANT_FAIL:
    case DHD_ERROR_GEOMETRY: return HapticFault::DeviceFault;
    default: return HapticFault::Other;
  }
}

constexpr auto kPeriod = std::chrono::microseconds(1000);  // 1 kHz

}  // namespace

ForceDimensionDevice::ModelLimits ForceDimensionDevice::limitsFor(int type) {
  // Data-sheet continuous forces and stiffnesses, as CHAI3D's Force Dimension driver lists them.
  switch (type) {
    case DHD_DEVICE_3DOF:
    case DHD_DEVICE_DELTA3: return {"delta.3", 20.0, 5.0};
    case DHD_DEVICE_6DOF:
    case DHD_DEVICE_6DOF_500:
    case DHD_DEVICE_DELTA6: return {"delta.6", 20.0, 5.0};
    case DHD_DEVICE_OMEGA:
    case DHD_DEVICE_OMEGA3: return {"omega.3", 12.0, 5.0};
    case DHD_DEVICE_OMEGA33:
    case DHD_DEVICE_OMEGA33_LEFT: return {"omega.6", 12.0, 5.0};
    case DHD_DEVICE_OMEGA331:
    case DHD_DEVICE_OMEGA331_LEFT: return {"omega.7", 12.0, 5.0};
    case DHD_DEVICE_SIGMA331:
    case DHD_DEVICE_SIGMA331_LEFT: return {"sigma.7", 12.0, 4.0};
    case DHD_DEVICE_FALCON: return {"Falcon", 8.0, 3.0};
    default: return {"Force Dimension device", 8.0, 3.0};  // the weakest known: never too much
  }
}

std::unique_ptr<ForceDimensionDevice> ForceDimensionDevice::open(const QString& libraryPath, QString* error,
                                                                 QObject* parent) {
  auto api = ForceDimensionApi::load(libraryPath, error);
  if (!api) return nullptr;
  std::unique_ptr<ForceDimensionDevice> device(new ForceDimensionDevice(std::move(api), parent));
  if (!device->HapticServoDevice::open(error)) return nullptr;
  return device;
}

ForceDimensionDevice::ForceDimensionDevice(std::shared_ptr<const ForceDimensionApi> api, QObject* parent)
    : HapticServoDevice(QStringLiteral("haptic:forcedimension:default"), tr("Force Dimension device"), parent),
      api_(std::move(api)) {}

ForceDimensionDevice::~ForceDimensionDevice() { closeDevice(); }

bool ForceDimensionDevice::openDevice(QString* error) {
  const ForceDimensionApi& d = *api_;
  if (d.dhdOpen() < 0) {
    *error = tr("No Force Dimension device could be opened (%1). Check that it is plugged in, switched on and "
                "not used by another program, then re-scan.")
                 .arg(d.describeLastError());
    return false;
  }
  id_ = d.dhdGetDeviceID();
  const char id = static_cast<char>(id_);
  const ModelLimits limits = limitsFor(d.dhdGetSystemType(id));
  QString name = QString::fromLatin1(limits.name);
  if (d.dhdGetSystemName)
    if (const char* n = d.dhdGetSystemName(id); n && *n) name = QString::fromLocal8Bit(n).trimmed();
  setDisplayName(name);
  setLimits(limits.maxForceN, limits.maxStiffnessNPerMm);
  // A device without a wrist (omega.3, delta.3, Falcon) has no orientation: the stylus points up.
  double frame[3][3];
  hasOrientation_ = d.dhdGetOrientationFrame(frame, id) >= 0;
  if (d.dhdSetForce(0, 0, 0, id) < 0 || d.dhdEnableForce(DHD_ON, id) < 0) {
    const int code = d.lastError();
    *error = faultMessage(classify(code), QStringLiteral("Force Dimension: ") + d.describeLastError());
    return false;
  }
  running_.store(true);
  thread_ = std::thread([this] { servoLoop(); });
  return true;
}

void ForceDimensionDevice::closeDevice() {
  running_.store(false);
  if (thread_.joinable()) thread_.join();
  if (id_ < 0 || !api_) return;
  const char id = static_cast<char>(id_);
  api_->dhdSetForce(0, 0, 0, id);  // best effort: the device may be gone
  api_->dhdEnableForce(DHD_OFF, id);
  api_->dhdClose(id);
  id_ = -1;
}

void ForceDimensionDevice::servoLoop() {
  auto next = std::chrono::steady_clock::now();
  while (running_.load(std::memory_order_relaxed)) {
    if (!servoFrame()) return;
    next += kPeriod;
    const auto now = std::chrono::steady_clock::now();
    // Behind by more than a few periods (the OS descheduled us): resume the rhythm from now
    // rather than rushing frames to catch up.
    if (now - next > 5 * kPeriod) next = now;
    std::this_thread::sleep_until(next);
  }
}

bool ForceDimensionDevice::servoFrame() {
  const ForceDimensionApi& d = *api_;
  const char id = static_cast<char>(id_);
  const auto fail = [&] {
    reportFault(classify(d.lastError()), QStringLiteral("Force Dimension: ") + d.describeLastError());
    d.dhdSetForce(0, 0, 0, id);  // best effort: never leave the last force on
    return false;
  };
  double p[3] = {0, 0, 0};
  if (d.dhdGetPosition(&p[0], &p[1], &p[2], id) < 0) return fail();
  Pose pose;
  pose.position = {p[0] * 1000.0, p[1] * 1000.0, p[2] * 1000.0};
  if (hasOrientation_) {
    double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    if (d.dhdGetOrientationFrame(m, id) < 0) return fail();
    glm::dmat3 r;
    for (int row = 0; row < 3; ++row)
      for (int c = 0; c < 3; ++c) r[c][row] = m[row][c];  // DHD rows, glm columns
    pose.rotation = sim::fromGlm(glm::normalize(glm::quat_cast(r)));
  }
  const unsigned int buttons = d.dhdGetButtonMask(id);
  const Vec3 f = servoForce();
  if (d.dhdSetForce(f[0], f[1], f[2], id) < 0) return fail();  // DHD_MOTOR_SATURATED (> 0) is fine
  if (!std::isfinite(pose.position[0]) || !std::isfinite(pose.position[1]) || !std::isfinite(pose.position[2])) {
    reportFault(HapticFault::DeviceFault, QStringLiteral("Force Dimension: a non-finite position"));
    return false;
  }
  publishSample(pose, buttons);
  return true;
}

}  // namespace fivrs::devices
