#include "OpenHapticsDevice.h"

#include <cmath>

#include "sim/streams/PoseGlm.h"

namespace fivrs::devices {
namespace {

using namespace hd;

HapticFault classify(HDerror code) {
  switch (code) {
    case HD_COMM_ERROR:
    case HD_COMM_CONFIG_ERROR:
    case HD_TIMER_ERROR:
    case HD_BAD_HANDLE: return HapticFault::CommunicationLost;
    case HD_WARM_MOTORS: return HapticFault::OverTemperature;
    case HD_DEVICE_FAULT:
    case HD_FORCE_ERROR:
    case HD_EXCEEDED_MAX_FORCE:
    case HD_EXCEEDED_MAX_FORCE_IMPULSE:
    case HD_EXCEEDED_MAX_VELOCITY: return HapticFault::DeviceFault;
    default: return HapticFault::Other;
  }
}

// HD_CURRENT_TRANSFORM: a column-major 4x4 matrix (OpenGL's layout), translation in mm.
Pose poseFromTransform(const double m[16]) {
  glm::dmat3 r;
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) r[c][row] = m[c * 4 + row];  // glm is column-major too
  Pose p;
  p.position = {m[12], m[13], m[14]};
  const glm::dquat q = glm::normalize(glm::quat_cast(r));
  p.rotation = sim::fromGlm(q);
  return p;
}

bool finite(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

}  // namespace

std::unique_ptr<OpenHapticsDevice> OpenHapticsDevice::open(const QString& libraryPath, QString* error, QObject* parent) {
  auto api = OpenHapticsApi::load(libraryPath, error);
  if (!api) return nullptr;
  std::unique_ptr<OpenHapticsDevice> device(new OpenHapticsDevice(std::move(api), parent));
  if (!device->HapticServoDevice::open(error)) return nullptr;
  return device;
}

OpenHapticsDevice::OpenHapticsDevice(std::shared_ptr<const OpenHapticsApi> api, QObject* parent)
    : HapticServoDevice(QStringLiteral("haptic:openhaptics:default"), tr("OpenHaptics device"), parent),
      api_(std::move(api)) {}

OpenHapticsDevice::~OpenHapticsDevice() { closeDevice(); }

bool OpenHapticsDevice::takeError(HapticFault* fault, QString* detail) const {
  const HDErrorInfo e = api_->hdGetError();
  if (e.errorCode == HD_SUCCESS) return false;
  *fault = classify(e.errorCode);
  *detail = QStringLiteral("OpenHaptics: ") + api_->describe(e);
  return true;
}

bool OpenHapticsDevice::openDevice(QString* error) {
  const OpenHapticsApi& hd = *api_;
  clearErrors();  // a previous session's leftovers
  handle_ = hd.hdInitDevice(HD_DEFAULT_DEVICE);
  HapticFault fault = HapticFault::Other;
  QString detail;
  const bool initError = takeError(&fault, &detail);
  if (handle_ == HD_INVALID_HANDLE || initError) {
    handle_ = HD_INVALID_HANDLE;
    *error = tr("No OpenHaptics device could be opened (%1). Check that the Touch is plugged in and set up "
                "(Touch Setup lists it as the default device), then re-scan.")
                 .arg(detail.isEmpty() ? tr("hdInitDevice failed") : detail);
    return false;
  }
  if (hd.hdGetString)
    if (const char* model = hd.hdGetString(HD_DEVICE_MODEL_TYPE); model && *model)
      setDisplayName(QString::fromLocal8Bit(model).trimmed());
  double maxForce = 0.0, maxStiffness = 0.0;
  hd.hdGetDoublev(HD_NOMINAL_MAX_FORCE, &maxForce);
  hd.hdGetDoublev(HD_NOMINAL_MAX_STIFFNESS, &maxStiffness);
  calibrationStyle_ = 0;
  hd.hdGetIntegerv(HD_CALIBRATION_STYLE, &calibrationStyle_);
  if (takeError(&fault, &detail) || !(maxForce > 0) || !std::isfinite(maxForce)) {
    *error = tr("The OpenHaptics device does not report its nominal maximum force (%1); it is not used, so "
                "that no force beyond its limit is ever sent. Update the OpenHaptics run-time.")
                 .arg(detail.isEmpty() ? tr("HD_NOMINAL_MAX_FORCE = %1").arg(maxForce) : detail);
    return false;
  }
  // HD reports N/mm; a device that gives none still gets a stiffness cap (a Touch's).
  setLimits(maxForce, std::isfinite(maxStiffness) && maxStiffness > 0 ? maxStiffness : 0.5);
  if (hd.hdCheckCalibration && hd.hdCheckCalibration() == HD_CALIBRATION_NEEDS_MANUAL_INPUT) {
    *error = faultMessage(HapticFault::NotCalibrated, tr("OpenHaptics: HD_CALIBRATION_NEEDS_MANUAL_INPUT"));
    return false;
  }
  hd.hdEnable(HD_FORCE_OUTPUT);
  stopping_.store(false);
  callback_ = hd.hdScheduleAsynchronous(&OpenHapticsDevice::servoCallback, this, HD_MAX_SCHEDULER_PRIORITY);
  scheduled_ = true;
  hd.hdStartScheduler();
  schedulerRunning_ = true;
  if (takeError(&fault, &detail)) {
    *error = faultMessage(fault, detail);
    return false;
  }
  return true;
}

void OpenHapticsDevice::closeDevice() {
  if (!api_) return;
  const OpenHapticsApi& hd = *api_;
  stopping_.store(true);
  // HD's own order: stop the scheduler (no callback runs after it returns), unschedule, disable.
  if (schedulerRunning_) hd.hdStopScheduler();
  schedulerRunning_ = false;
  if (scheduled_) hd.hdUnschedule(callback_);
  scheduled_ = false;
  if (handle_ != HD_INVALID_HANDLE) hd.hdDisableDevice(handle_);
  handle_ = HD_INVALID_HANDLE;
  clearErrors();
}

void OpenHapticsDevice::clearErrors() const {
  // HD keeps a stack of errors; bounded, in case a library never reports the stack empty.
  for (int i = 0; i < 64 && api_->hdGetError().errorCode != HD_SUCCESS; ++i) {}
}

HDCallbackCode OpenHapticsDevice::servoCallback(void* self) { return static_cast<OpenHapticsDevice*>(self)->servo(); }

// HD's scheduler thread, once a millisecond.
HDCallbackCode OpenHapticsDevice::servo() {
  const OpenHapticsApi& hd = *api_;
  if (stopping_.load(std::memory_order_relaxed)) return HD_CALLBACK_DONE;
  hd.hdBeginFrame(handle_);
  double transform[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  hd.hdGetDoublev(HD_CURRENT_TRANSFORM, transform);
  HDint buttons = 0;
  hd.hdGetIntegerv(HD_CURRENT_BUTTONS, &buttons);
  const Vec3 force = servoForce();
  hd.hdSetDoublev(HD_CURRENT_FORCE, force.data());
  hd.hdEndFrame(handle_);

  HapticFault fault = HapticFault::Other;
  QString detail;
  if (takeError(&fault, &detail)) {
    reportFault(fault, detail);
    return HD_CALLBACK_DONE;  // nothing more is rendered; the GUI side closes the device
  }
  if (hd.hdCheckCalibration) {
    const HDenum calibration = hd.hdCheckCalibration();
    const HDenum style = (calibrationStyle_ & HD_CALIBRATION_AUTO)       ? HD_CALIBRATION_AUTO
                         : (calibrationStyle_ & HD_CALIBRATION_INKWELL) ? HD_CALIBRATION_INKWELL
                                                                        : 0;
    if (calibration == HD_CALIBRATION_NEEDS_UPDATE && hd.hdUpdateCalibration && style != 0) {
      // Drift HD corrects itself (auto, or the stylus resting in the inkwell), between frames.
      hd.hdUpdateCalibration(style);
    } else if (calibration == HD_CALIBRATION_NEEDS_MANUAL_INPUT) {
      reportFault(HapticFault::NotCalibrated, QStringLiteral("OpenHaptics: HD_CALIBRATION_NEEDS_MANUAL_INPUT"));
      return HD_CALLBACK_DONE;
    }
  }
  if (!finite(transform, 16)) {
    reportFault(HapticFault::DeviceFault, QStringLiteral("OpenHaptics: a non-finite stylus transform"));
    return HD_CALLBACK_DONE;
  }
  publishSample(poseFromTransform(transform), static_cast<uint32_t>(buttons));
  return HD_CALLBACK_CONTINUE;
}

}  // namespace fivrs::devices
