// A stand-in for Force Dimension's libdhd.so, built by the tests so the DHD back-end runs without a
// device or the SDK. It implements the DHD calls ForceDimensionDevice uses, with the signatures and
// constant values of the vendor's public dhdc.h: positions in metres, `char` device IDs, negative
// returns with a per-thread last error. A frame is one dhdGetPosition call (the back-end's servo
// loop reads the position first); in stepped mode that call waits for the test's grant, as a real
// device's USB read waits for the device. Constants are typed in again here on purpose (see
// StandInHd.cpp).
#include <mutex>

#include "StandInDevice.h"

namespace {

constexpr int kNoError = 0, kErrorNotAvailable = 6;
constexpr int kOmega7 = 35;

struct State {
  fivrs::standin::StandInDevice device;
  std::mutex mutex;
  bool open = false;
  bool forces = false;
  bool frameOpen = false;  // a granted frame is being served (until the next position read)
  int systemType = kOmega7;
};

State& state() {
  static State s;
  return s;
}

thread_local int lastError = kNoError;

const char* errorText(int code) {
  switch (code) {
    case 0: return "no error";
    case 2: return "communication error between the host and the device (stand-in)";
    case 5: return "no device found (stand-in)";
    case 7: return "timeout (stand-in)";
    case 12: return "device not ready (stand-in)";
    default: return "stand-in DHD error";
  }
}

bool isOpen() {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  return s.open;
}

int fail(int code) {
  lastError = code;
  return -1;
}

}  // namespace

extern "C" {

// --- the DHD API ---------------------------------------------------------------------------------

int dhdOpen() {
  State& s = state();
  if (const int e = s.device.openError()) return fail(e);
  std::lock_guard<std::mutex> lock(s.mutex);
  s.open = true;
  s.frameOpen = false;
  return 0;
}

int dhdClose(char) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.open = false;
  s.forces = false;
  return 0;
}

int dhdGetDeviceID() { return isOpen() ? 0 : fail(kErrorNotAvailable); }

int dhdGetSystemType(char) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  return s.systemType;
}

const char* dhdGetSystemName(char) { return "Force Dimension stand-in"; }

int dhdEnableForce(unsigned char on, char) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (!s.open) return fail(kErrorNotAvailable);
  s.forces = on != 0;
  return 0;
}

int dhdGetPosition(double* px, double* py, double* pz, char) {
  State& s = state();
  if (!isOpen()) return fail(kErrorNotAvailable);
  bool wasOpen = false;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    wasOpen = s.frameOpen;
  }
  if (wasOpen) s.device.endFrame();
  const bool granted = s.device.beginFrame(2);
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.frameOpen = granted;
  }
  if (granted)
    if (const int e = s.device.takeError()) {
      // The frame ends in the error: the device answered no more.
      {
        std::lock_guard<std::mutex> lock(s.mutex);
        s.frameOpen = false;
      }
      s.device.endFrame();
      return fail(e);
    }
  const FivrsStandInSample p = s.device.sample();
  *px = p.positionMm[0] / 1000.0;
  *py = p.positionMm[1] / 1000.0;
  *pz = p.positionMm[2] / 1000.0;
  return 0;
}

int dhdGetOrientationFrame(double m[3][3], char) {
  if (!isOpen()) return fail(kErrorNotAvailable);
  const FivrsStandInSample p = state().device.sample();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[r][c] = p.rotation[r * 3 + c];
  return 0;
}

unsigned int dhdGetButtonMask(char) { return state().device.sample().buttons; }

int dhdSetForce(double fx, double fy, double fz, char) {
  State& s = state();
  bool record = false;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    if (!s.open) return fail(kErrorNotAvailable);
    record = s.forces;
  }
  const double f[3] = {fx, fy, fz};
  if (record) s.device.recordForce(f);
  return 0;
}

int dhdErrorGetLast() { return lastError; }
const char* dhdErrorGetLastStr() { return errorText(lastError); }

// --- test controls -------------------------------------------------------------------------------

void fivrs_standin_dhd_reset(void) {
  State& s = state();
  s.device.reset();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.open = s.forces = s.frameOpen = false;
  s.systemType = kOmega7;
}
void fivrs_standin_dhd_set_trajectory(const FivrsStandInSample* samples, int count) {
  state().device.setTrajectory(samples, count);
}
void fivrs_standin_dhd_set_stepped(int on) { state().device.setStepped(on != 0); }
int fivrs_standin_dhd_step(int frames) { return state().device.step(frames) ? 1 : 0; }
void fivrs_standin_dhd_inject_error(int code, long long atFrame) { state().device.injectError(code, atFrame); }
void fivrs_standin_dhd_set_open_error(int code) { state().device.setOpenError(code); }
void fivrs_standin_dhd_set_model(double systemType) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.systemType = int(systemType);
}
long long fivrs_standin_dhd_frames(void) { return state().device.frames(); }
int fivrs_standin_dhd_forces(double* xyz, int max) { return state().device.forces(xyz, max); }
int fivrs_standin_dhd_state(void) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  return (s.open ? 1 : 0) | (s.open && s.device.frames() > 0 ? 2 : 0) | (s.forces ? 4 : 0);
}

}  // extern "C"
