#pragma once
// Pupil Capture (Pupil Labs) over its network API, on a thread of its own:
//  1. Pupil Remote (REQ, PupilRemote.h): "SUB_PORT" gives the port to subscribe to; "T <session
//     time>" sets Pupil's clock to the session clock; then "t" round trips measure what is left
//     of the offset (offset = pupil time - midpoint of the request's send and reply times, from
//     the round trip that took least time of a few) and it is subtracted from every time stamp.
//     It is measured again every resyncSeconds (never set again: that would jump the times of
//     Pupil's own recording), so slow drift is followed.
//  2. A SUB socket on HOST:<SUB_PORT> subscribed to "gaze." and "pupil." (PupilDecoder.h).
//  3. Loss: when no data came for dataTimeoutS, a "t" probe asks whether Pupil Capture is still
//     there (it may just have no eye cameras running); no answer means lost: status
//     Reconnecting, sockets closed, a new connection tried every retrySeconds, and the clock
//     synced again (a restarted Pupil Capture starts a new clock).
// Recording: startRecording() sends "R <name>", stopRecording() "r" (as soon as connected).
// Calibration: Pupil Capture's HMD calibration plugin (PupilCalibration.h), its notifications
// sent in order by the tracker's thread through Pupil Remote; the results Pupil publishes
// (notify.calibration.*) come on the subscription. The reference time stamps go out in Pupil
// time: the session time plus the offset measured with "t" (measured again just before the
// calibration starts).
#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "plugins/EyeTracker.h"
#include "sim/streams/GazeQueue.h"

namespace fivrs::eyetracking::pupil {

struct PupilOptions {
  std::string host = "127.0.0.1";
  int port = 50020;
  int requestTimeoutMs = 1000;  // for each Pupil Remote reply
  double retrySeconds = 1.0;    // between connection attempts
  double dataTimeoutS = 1.0;    // no data this long: probe whether the tracker is still there
  double resyncSeconds = 10.0;  // clock offset measured again this often
  int syncRounds = 5;           // "t" round trips per measurement
  // Samples whose time is further than this from the session clock are rejected (data of an
  // old clock, before "T" took effect, or garbage).
  double maxClockErrorS = 5.0;
  // Pupil Capture's headset calibration plugin: "HMD_Calibration" (2D, Pupil 1.x, hmd-eyes'
  // default), "HMD_Calibration_3D" or, for Pupil 2 and later, "HMD3DChoreographyPlugin" (both
  // read mm_pos). URL: ?calibration_plugin=NAME.
  std::string calibrationPlugin = "HMD_Calibration";
};

class PupilTracker : public EyeTracker {
 public:
  explicit PupilTracker(PupilOptions options);
  ~PupilTracker() override;

  void start(SessionClock clock) override;
  void stop() override;
  TrackerStatus status() const override;
  void takeSamples(sim::GazeBatch& out) override;
  void startRecording(const std::string& name) override;
  void stopRecording() override;
  std::string describe() const override;
  bool calibrates() const override { return true; }
  void startCalibration(const CalibrationSetup& setup) override;
  void addCalibrationReferences(const std::vector<CalibrationReference>& references) override;
  void stopCalibration() override;

  const PupilOptions& options() const { return options_; }

 private:
  class Connection;  // one connection to Pupil Capture, on the tracker's thread (PupilTracker.cpp)
  friend class Connection;

  void run();
  void setState(TrackerState state, const std::string& message);
  void note(const std::string& message);  // message only
  // The calibration ends in failure (under mutex_): its steps not sent yet are dropped.
  void failCalibrationLocked(CalibrationFailure failure, const std::string& why);

  // One notification of a calibration, queued for the tracker's thread.
  struct CalibrationStep {
    enum class Kind { Start, References, Stop } kind = Kind::Start;
    CalibrationSetup setup;
    std::vector<CalibrationReference> references;
  };

  PupilOptions options_;
  std::string endpoint_;
  SessionClock clock_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  sim::GazeQueue samples_;

  mutable std::mutex mutex_;  // guards status_ and the commands
  TrackerStatus status_;
  bool recordingWanted_ = false;  // what startRecording()/stopRecording() asked for
  std::string recordingName_;
  std::deque<CalibrationStep> calibrationSteps_;
  uint64_t calibrationGeneration_ = 0;  // one more per startCalibration()

  // The tracker's thread only: what Pupil Capture was last told (kept across reconnects).
  bool remoteRecording_ = false;
  std::string remoteName_;
};

}  // namespace fivrs::eyetracking::pupil
