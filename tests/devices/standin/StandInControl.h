#pragma once
// The test-only controls of the stand-in vendor libraries (libHD.so and libdhd.so built by the
// tests, see StandInHd.cpp and StandInDhd.cpp): they play a scripted stylus trajectory, one sample
// per servo frame, and record every force they are sent, so the tests see exactly what a device
// would. The tests link the stand-ins and call these; the back-ends dlopen the same files.
#ifdef __cplusplus
extern "C" {
#endif

struct FivrsStandInSample {
  double positionMm[3];  // device frame
  double rotation[9];    // device frame, row-major
  unsigned buttons;      // bit 0 = button 1
};

// Each library has the same controls under its prefix: fivrs_standin_hd_* and fivrs_standin_dhd_*.
#define FIVRS_STANDIN_CONTROLS(P)                                                                  \
  /* Back to a fresh device: no trajectory (the origin), real-time frames, no errors. */           \
  void fivrs_standin_##P##_reset(void);                                                             \
  /* The stylus follows samples[0..count): one per frame, the last one held. */                     \
  void fivrs_standin_##P##_set_trajectory(const struct FivrsStandInSample* samples, int count);     \
  /* Stepped mode: a frame runs only when fivrs_standin_*_step grants it (deterministic tests). */  \
  void fivrs_standin_##P##_set_stepped(int on);                                                     \
  /* Grants `frames` frames and waits until the back-end has taken them in (1 = done, 0 = 5 s    */ \
  /* passed without the back-end asking for them). */                                               \
  int fivrs_standin_##P##_step(int frames);                                                         \
  /* The vendor error code the device reports at frame `atFrame` (-1: the next frame). */           \
  void fivrs_standin_##P##_inject_error(int code, long long atFrame);                               \
  /* The error opening fails with (0: opening works). */                                             \
  void fivrs_standin_##P##_set_open_error(int code);                                                \
  /* HD: the nominal maximum force (N); DHD: the system type (which sets the model's limits). */   \
  void fivrs_standin_##P##_set_model(double value);                                                 \
  long long fivrs_standin_##P##_frames(void);                                                       \
  /* Copies up to `max` recorded forces (x, y, z each, oldest first); returns how many exist. */   \
  int fivrs_standin_##P##_forces(double* xyz, int max);                                             \
  /* 1 open, 2 servo running (HD scheduler / DHD reads), 4 forces enabled. */                       \
  int fivrs_standin_##P##_state(void);

FIVRS_STANDIN_CONTROLS(hd)
FIVRS_STANDIN_CONTROLS(dhd)

// HD only: what hdCheckCalibration reports (0x5000 OK, 0x5001 needs update, 0x5002 manual).
void fivrs_standin_hd_set_calibration(unsigned status);

#ifdef __cplusplus
}
#endif
