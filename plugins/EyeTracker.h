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

#define FIVRS_EYE_TRACKER_FACTORY_IID "org.fivrs.EyeTrackerFactory/1"
Q_DECLARE_INTERFACE(fivrs::eyetracking::EyeTrackerFactory, FIVRS_EYE_TRACKER_FACTORY_IID)
