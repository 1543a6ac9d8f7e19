#pragma once
// The eye-tracker plugin interface. A plugin (a Qt plugin in the application's own plugin folder,
// EyeTrackerLoader.h) provides an EyeTrackerFactory that makes trackers for the URL schemes it
// names in its metadata ({"schemes": ["pupil"]}); a tracker runs its own thread, connects and
// reconnects by itself and hands out samples on the session clock.
//
// Everything here is inline: the host and each plugin see one definition, and nothing of the
// host's static libraries is linked into a plugin twice.
//
// Use from a session:
//   QString error;
//   auto tracker = eyetracking::createEyeTracker("pupil://127.0.0.1:50020", &error);  // null: error
//   recorderOptions.gaze = true;                        // before the SessionRecorder starts
//   tracker->start([clock] { return clock.seconds(); });  // the session clock, thread-safe
//   tracker->startRecording(sessionId);                 // Pupil Capture's own recording, optional
//   every frame: sim::GazeBatch b; tracker->takeSamples(b); recorder.gazeInput().push(b);
//   status line: tracker->status() (state, message, counters)
//   at the end: tracker->stopRecording(); tracker->stop();
//
// Threads: start(), stop(), status(), takeSamples() and the recording commands may be called from
// any thread (the session's); nothing here ever blocks on the network. Never call them from the
// haptic thread: status() and takeSamples() take a small mutex.
#include <QString>
#include <QStringList>
#include <QUrl>
#include <QtPlugin>

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/streams/GazeSample.h"

namespace fivrs::eyetracking {

// Seconds since the session start: the clock every recorded group uses. Called from the
// tracker's thread, so it must be thread-safe (a steady_clock difference is).
using SessionClock = std::function<double()>;

enum class TrackerState {
  Stopped,       // before start() and after stop()
  Connecting,    // trying to reach the tracker for the first time
  Connected,     // talking to it; samples flow when its cameras run
  Reconnecting,  // was connected, lost it (no answer): retrying every retry interval
  Failed,        // it answers, but not as the protocol says (wrong service on that port?); retrying
};

inline const char* trackerStateName(TrackerState s) {
  switch (s) {
    case TrackerState::Stopped: return "stopped";
    case TrackerState::Connecting: return "connecting";
    case TrackerState::Connected: return "connected";
    case TrackerState::Reconnecting: return "reconnecting";
    case TrackerState::Failed: return "failed";
  }
  return "?";
}

// A calibration the tracker computes itself from targets the session shows (Pupil Capture: its
// HMD calibration plugin, driven as Pupil's headset integrations drive it). The session shows
// each target and tells the tracker where it was and when; the tracker fits its gaze mapping.
struct CalibrationSetup {
  int frameWidth = 1000, frameHeight = 1000;  // pixels of the view the targets are shown in
};
struct CalibrationReference {
  double time = 0.0;             // session clock: the target was shown here at this time
  double normX = 0, normY = 0;   // in the view, 0..1, origin bottom left
  double mm[3] = {0, 0, 0};      // in the view camera's frame, mm: x right, y up, z ahead
};
enum class CalibrationState {
  None,       // none asked for since start()
  Running,    // started: references are being sent
  Computing,  // all sent; the tracker fits its mapping (Pupil says when it is done, or not)
  Succeeded,  // the tracker reported success
  Failed,     // refused, no answer, lost, or the tracker reported failure: message says why
};
inline const char* calibrationStateName(CalibrationState s) {
  switch (s) {
    case CalibrationState::None: return "none";
    case CalibrationState::Running: return "running";
    case CalibrationState::Computing: return "computing";
    case CalibrationState::Succeeded: return "succeeded";
    case CalibrationState::Failed: return "failed";
  }
  return "?";
}
// Why a calibration failed; the numbers are the eye_calibration_failed event's value in the
// recording (sim/streams/SimulationOutput.h).
enum class CalibrationFailure {
  None = 0,
  Refused = 1,        // the tracker answered, but did not take a step
  NoAnswer = 2,       // no reply, or the tracker was lost during the calibration
  FewSamples = 3,     // too few confident pupil samples on the targets (the session's check)
  TrackerFailed = 4,  // the tracker tried and reported failure (Pupil: calibration.failed)
  NotConnected = 5,
};
struct CalibrationStatus {
  CalibrationState state = CalibrationState::None;
  CalibrationFailure failure = CalibrationFailure::None;
  std::string message;          // what is going on, or what went wrong and what to do
  uint64_t referencesSent = 0;  // reference points the tracker accepted
};

struct TrackerStatus {
  TrackerState state = TrackerState::Stopped;
  std::string message;   // one line for the GUI: what is going on, or what is wrong and what to do
  std::string endpoint;  // e.g. "tcp://127.0.0.1:50020"
  uint64_t gazeSamples = 0, pupilSamples = 0;  // received (on the session clock)
  uint64_t rejected = 0;  // messages that could not be read, or time stamps far from the clock
  uint64_t dropped = 0;   // samples lost because takeSamples() was not called for long
  uint64_t connects = 0;  // successful connections: 1, then one more per reconnect
  double clockOffsetS = NAN;    // tracker clock - session clock, subtracted from every time stamp
  double roundTripS = NAN;      // of the time-sync round trip the offset came from
  double lastSampleTime = NAN;  // session clock
  bool recording = false;       // the tracker's own recording is running (startRecording)
  CalibrationStatus calibration;
};

class EyeTracker {
 public:
  virtual ~EyeTracker() = default;  // stops
  EyeTracker() = default;
  EyeTracker(const EyeTracker&) = delete;
  EyeTracker& operator=(const EyeTracker&) = delete;

  // Starts the tracker's thread, which connects (and reconnects, and syncs the tracker's clock
  // to `clock`) by itself. Returns at once.
  virtual void start(SessionClock clock) = 0;
  // Stops the thread and closes the connection (within a few tenths of a second); idempotent.
  virtual void stop() = 0;
  virtual TrackerStatus status() const = 0;
  // Appends the samples received since the last call (session clock, oldest first) to `out`.
  virtual void takeSamples(sim::GazeBatch& out) = 0;
  // The tracker's own recording (Pupil Capture: its recording folder, named `name`). Sent by the
  // tracker's thread as soon as it is connected; repeated after a reconnect while wanted.
  virtual void startRecording(const std::string& name) = 0;
  virtual void stopRecording() = 0;
  // The tracker's own calibration (CalibrationSetup above). calibrates(): whether it has one; a
  // tracker without one only validates the mapping it has. startCalibration() begins a new one
  // (a running one is abandoned); references go in target by target; stopCalibration() asks for
  // the fit. All return at once: the tracker's thread sends them in order, and
  // status().calibration says how it went. A tracker that is not connected fails at once.
  virtual bool calibrates() const { return false; }
  virtual void startCalibration(const CalibrationSetup&) {}
  virtual void addCalibrationReferences(const std::vector<CalibrationReference>&) {}
  virtual void stopCalibration() {}
  // "Pupil Capture at tcp://127.0.0.1:50020"
  virtual std::string describe() const = 0;
};

class EyeTrackerFactory {
 public:
  virtual ~EyeTrackerFactory() = default;
  // The URL schemes this plugin handles (also in its metadata, read before it is loaded).
  virtual QStringList schemes() const = 0;
  // Null, with *error saying what is wrong with the URL, when it cannot make one.
  virtual std::unique_ptr<EyeTracker> create(const QUrl& url, QString* error) const = 0;
};

}  // namespace fivrs::eyetracking

// /2: the calibration calls (a plugin built against /1 has another vtable and is not loaded).
#define FIVRS_EYE_TRACKER_FACTORY_IID "org.fivrs.EyeTrackerFactory/2"
Q_DECLARE_INTERFACE(fivrs::eyetracking::EyeTrackerFactory, FIVRS_EYE_TRACKER_FACTORY_IID)
