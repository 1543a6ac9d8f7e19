// A stand-in for OpenHaptics' libHD.so, built by the tests so the OpenHaptics back-end runs without
// a Touch or the SDK. It implements the HD calls OpenHapticsDevice uses, with the signatures and
// constant values of the vendor's public headers (hdDefines.h, hdDevice.h, hdScheduler.h): a
// scheduler thread that runs the scheduled callbacks once per frame (1 kHz, or one frame per
// step in stepped mode), a device that plays the trajectory, an error stack, and a record of
// every force set. Deliberately independent of devices/OpenHapticsApi.h: its constants are typed
// in again here, so a wrong value on either side fails the tests.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "StandInDevice.h"

namespace {

using HHD = unsigned int;
using HDenum = unsigned int;
using HDerror = unsigned int;
using HDCallbackCode = unsigned int;
using HDSchedulerHandle = unsigned long;
using HDSchedulerCallback = HDCallbackCode (*)(void*);
struct HDErrorInfo {
  HDerror errorCode;
  int internalErrorCode;
  HHD hHD;
};

constexpr HDerror kSuccess = 0x0000, kDeviceAlreadyInitiated = 0x0301, kIllegalBegin = 0x0400;
constexpr HDenum kCurrentButtons = 0x2000, kCurrentPosition = 0x2050, kCurrentTransform = 0x2052,
                 kDeviceModelType = 0x2501, kCalibrationStyle = 0x2555, kNominalMaxStiffness = 0x2602,
                 kNominalMaxForce = 0x2603, kCurrentForce = 0x2700, kForceOutput = 0x4000;
constexpr HDenum kCalibrationOk = 0x5000, kCalibrationInkwell = 1 << 2;
constexpr HDCallbackCode kCallbackDone = 0;
constexpr HHD kInvalidHandle = 0xFFFFFFFF, kHandle = 1;

struct Scheduled {
  HDSchedulerHandle handle;
  HDSchedulerCallback callback;
  void* data;
};

struct State {
  fivrs::standin::StandInDevice device;
  std::mutex mutex;  // everything below
  std::vector<HDErrorInfo> errors;
  std::vector<Scheduled> callbacks;
  HDSchedulerHandle nextHandle = 1;
  bool initialized = false;
  bool forceOutput = false;
  bool inFrame = false;
  double maxForce = 3.3;
  unsigned calibration = kCalibrationOk;
  FivrsStandInSample sample{};
  std::thread scheduler;
  std::atomic<bool> running{false};
};

State& state() {
  static State s;
  return s;
}

void pushError(HDerror code) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.errors.push_back(HDErrorInfo{code, int(code), kHandle});
}

void schedulerLoop() {
  State& s = state();
  auto next = std::chrono::steady_clock::now();
  while (s.running.load()) {
    if (!s.device.beginFrame(2)) continue;
    std::vector<Scheduled> run;
    {
      std::lock_guard<std::mutex> lock(s.mutex);
      run = s.callbacks;
    }
    for (const Scheduled& c : run)
      if (c.callback(c.data) == kCallbackDone) {
        std::lock_guard<std::mutex> lock(s.mutex);
        s.callbacks.erase(std::remove_if(s.callbacks.begin(), s.callbacks.end(),
                                         [&](const Scheduled& o) { return o.handle == c.handle; }),
                          s.callbacks.end());
      }
    s.device.endFrame();
    next += std::chrono::milliseconds(1);
    if (std::chrono::steady_clock::now() - next > std::chrono::milliseconds(5)) next = std::chrono::steady_clock::now();
    std::this_thread::sleep_until(next);
  }
}

}  // namespace

extern "C" {

// --- the HD API ----------------------------------------------------------------------------------

HHD hdInitDevice(const char* config) {
  State& s = state();
  if (config != nullptr) {  // only HD_DEFAULT_DEVICE is configured here
    pushError(0x0303);      // HD_COMM_CONFIG_ERROR
    return kInvalidHandle;
  }
  if (const int e = s.device.openError()) {
    pushError(HDerror(e));
    return kInvalidHandle;
  }
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.initialized) {
    s.errors.push_back(HDErrorInfo{kDeviceAlreadyInitiated, 0, kHandle});
    return kInvalidHandle;
  }
  s.initialized = true;
  return kHandle;
}

void hdDisableDevice(HHD) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.initialized = false;
  s.forceOutput = false;
}

void hdBeginFrame(HHD h) {
  State& s = state();
  const FivrsStandInSample sample = s.device.sample();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (h != kHandle || !s.initialized || s.inFrame) {
    s.errors.push_back(HDErrorInfo{kIllegalBegin, 0, h});
    return;
  }
  s.inFrame = true;
  s.sample = sample;
}

void hdEndFrame(HHD) {
  State& s = state();
  const int injected = s.device.takeError();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.inFrame = false;
  if (injected) s.errors.push_back(HDErrorInfo{HDerror(injected), injected, kHandle});
}

HDErrorInfo hdGetError() {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.errors.empty()) return HDErrorInfo{kSuccess, 0, kHandle};
  const HDErrorInfo e = s.errors.back();  // most recent first, as HD does
  s.errors.pop_back();
  return e;
}

const char* hdGetErrorString(HDerror code) {
  switch (code) {
    case 0x0200: return "Motors are too warm (stand-in)";
    case 0x0302: return "Communication error (stand-in)";
    default: return "Stand-in HD error";
  }
}

void hdEnable(HDenum cap) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (cap == kForceOutput) s.forceOutput = true;
}

void hdGetDoublev(HDenum name, double* v) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  const FivrsStandInSample& p = s.sample;
  switch (name) {
    case kCurrentPosition:
      for (int i = 0; i < 3; ++i) v[i] = p.positionMm[i];
      break;
    case kCurrentTransform:  // column-major
      for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) v[c * 4 + r] = p.rotation[r * 3 + c];
        v[c * 4 + 3] = 0.0;
      }
      for (int i = 0; i < 3; ++i) v[12 + i] = p.positionMm[i];
      v[15] = 1.0;
      break;
    case kNominalMaxForce: v[0] = s.maxForce; break;
    case kNominalMaxStiffness: v[0] = 0.5; break;
    default: s.errors.push_back(HDErrorInfo{0x0100, 0, kHandle});  // HD_INVALID_ENUM
  }
}

void hdGetIntegerv(HDenum name, int* v) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (name == kCurrentButtons) v[0] = int(s.sample.buttons);
  else if (name == kCalibrationStyle) v[0] = int(kCalibrationInkwell);
  else s.errors.push_back(HDErrorInfo{0x0100, 0, kHandle});
}

const char* hdGetString(HDenum name) { return name == kDeviceModelType ? "Touch (stand-in)" : ""; }

void hdSetDoublev(HDenum name, const double* v) {
  State& s = state();
  bool record = false;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    if (name != kCurrentForce) {
      s.errors.push_back(HDErrorInfo{0x0100, 0, kHandle});
      return;
    }
    record = s.forceOutput && s.inFrame;
  }
  if (record) s.device.recordForce(v);
}

HDenum hdCheckCalibration() {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  return s.calibration;
}

void hdUpdateCalibration(HDenum) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.calibration == 0x5001) s.calibration = kCalibrationOk;  // drift is corrected; manual input is not
}

void hdStartScheduler() {
  State& s = state();
  if (s.running.exchange(true)) return;
  s.scheduler = std::thread(schedulerLoop);
}

void hdStopScheduler() {
  State& s = state();
  if (!s.running.exchange(false)) return;
  if (s.scheduler.joinable()) s.scheduler.join();
}

HDSchedulerHandle hdScheduleAsynchronous(HDSchedulerCallback callback, void* data, unsigned short) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  const HDSchedulerHandle h = s.nextHandle++;
  s.callbacks.push_back(Scheduled{h, callback, data});
  return h;
}

void hdUnschedule(HDSchedulerHandle h) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.callbacks.erase(std::remove_if(s.callbacks.begin(), s.callbacks.end(), [&](const Scheduled& c) { return c.handle == h; }),
                    s.callbacks.end());
}

// --- test controls -------------------------------------------------------------------------------

void fivrs_standin_hd_reset(void) {
  hdStopScheduler();
  State& s = state();
  s.device.reset();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.errors.clear();
  s.callbacks.clear();
  s.initialized = s.forceOutput = s.inFrame = false;
  s.maxForce = 3.3;
  s.calibration = kCalibrationOk;
  s.sample = FivrsStandInSample{{0, 0, 0}, {1, 0, 0, 0, 1, 0, 0, 0, 1}, 0};
}
void fivrs_standin_hd_set_trajectory(const FivrsStandInSample* samples, int count) {
  state().device.setTrajectory(samples, count);
}
void fivrs_standin_hd_set_stepped(int on) { state().device.setStepped(on != 0); }
int fivrs_standin_hd_step(int frames) { return state().device.step(frames) ? 1 : 0; }
void fivrs_standin_hd_inject_error(int code, long long atFrame) { state().device.injectError(code, atFrame); }
void fivrs_standin_hd_set_open_error(int code) { state().device.setOpenError(code); }
void fivrs_standin_hd_set_model(double maxForceN) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.maxForce = maxForceN;
}
long long fivrs_standin_hd_frames(void) { return state().device.frames(); }
int fivrs_standin_hd_forces(double* xyz, int max) { return state().device.forces(xyz, max); }
int fivrs_standin_hd_state(void) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  return (s.initialized ? 1 : 0) | (s.running.load() && !s.callbacks.empty() ? 2 : 0) | (s.forceOutput ? 4 : 0);
}
void fivrs_standin_hd_set_calibration(unsigned status) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.calibration = status;
}

}  // extern "C"
