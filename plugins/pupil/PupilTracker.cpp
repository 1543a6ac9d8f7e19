#include "PupilTracker.h"

#include <pthread.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <zmq.hpp>

#include "PupilCalibration.h"
#include "PupilDecoder.h"
#include "PupilRemote.h"

namespace fivrs::eyetracking::pupil {

namespace {

using SteadyClock = std::chrono::steady_clock;
constexpr int kPollMs = 20;          // data wait per cycle; also how soon stop() is seen
constexpr double kHoldPupilS = 0.1;  // a held 2D pupil datum goes out after this without news

double seconds(SteadyClock::duration d) { return std::chrono::duration<double>(d).count(); }

// Locale-independent: Qt sets the C locale from the environment, where strtod may want a comma.
std::optional<double> parseNumber(const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr == text.data() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string formatTime(double t) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, t, std::chars_format::fixed, 6);
  return ec == std::errc() ? std::string(buf, ptr) : "0.0";
}

std::string quoted(const std::string& s) { return "'" + s.substr(0, 60) + "'"; }

// Pupil Remote's answers to a notification: Pupil 1.x says it was received, later versions that
// it was forwarded to the plugins. Anything else is a refusal.
bool notificationAccepted(const std::string& reply) {
  return reply == "Notification received." || reply == "Message forwarded.";
}

}  // namespace

// One connection to Pupil Capture, on the tracker's thread: opened, serviced until lost, closed.
class PupilTracker::Connection {
 public:
  Connection(PupilTracker& tracker, zmq::context_t& context)
      : t_(tracker),
        context_(context),
        remote_(context, tracker.endpoint_, tracker.options_.requestTimeoutMs,
                [&tracker] { return tracker.stop_.load(std::memory_order_relaxed); }) {}

  std::string error;           // why open() failed or the connection was lost
  bool protocolError = false;  // it answered, but not as Pupil Remote does

  bool open() {
    error.clear();
    protocolError = false;
    const std::optional<std::string> port = remote_.request("SUB_PORT");
    if (!port) return fail(remote_.error());
    const std::optional<double> number = parseNumber(*port);
    if (!number || *number < 1 || *number > 65535 || *number != std::floor(*number)) {
      protocolError = true;
      return fail(t_.endpoint_ + " answered SUB_PORT with " + quoted(*port) + ", not a port number: is that Pupil Remote?");
    }
    subPort_ = int(*number);
    if (!syncClock(true)) return false;
    try {
      sub_ = std::make_unique<zmq::socket_t>(context_, zmq::socket_type::sub);
      sub_->set(zmq::sockopt::linger, 0);
      sub_->set(zmq::sockopt::ipv6, 1);
      sub_->connect("tcp://" + t_.options_.host + ":" + std::to_string(subPort_));
      sub_->set(zmq::sockopt::subscribe, "gaze.");
      sub_->set(zmq::sockopt::subscribe, "pupil.");
      sub_->set(zmq::sockopt::subscribe, "notify.calibration.");
    } catch (const zmq::error_t& e) {
      return fail("cannot subscribe to port " + std::to_string(subPort_) + " of " + t_.options_.host + ": " + e.what());
    }
    decoder_.reset();
    told_ = false;
    lastData_ = lastProbe_ = lastSync_ = lastPupil_ = SteadyClock::now();
    waitingNoted_ = false;
    return true;
  }

  std::string connectedMessage() const {
    char offset[64];
    std::snprintf(offset, sizeof offset, "%+.2f ms (round trip %.2f ms)", 1e3 * offset_, 1e3 * roundTrip_);
    return "connected to Pupil Capture at " + t_.endpoint_ + ", data on port " + std::to_string(subPort_) +
           "; clock offset " + offset;
  }

  // One cycle: data for up to kPollMs, recording commands, liveness and clock checks. False
  // when the tracker is lost (error says why).
  bool service() {
    const bool got = readData();
    const auto now = SteadyClock::now();
    if (got) {
      lastData_ = now;
      if (waitingNoted_) t_.note(connectedMessage()), waitingNoted_ = false;
    }
    if (!sendRecordingCommands()) return false;
    if (!sendCalibrationSteps()) return false;
    const double quiet = seconds(now - lastData_);
    if (quiet > t_.options_.dataTimeoutS && seconds(now - lastProbe_) > t_.options_.dataTimeoutS) {
      lastProbe_ = now;
      char span[32];
      std::snprintf(span, sizeof span, "%.1f s", quiet);
      if (!syncClock(false)) {
        error = "no data for " + std::string(span) + " and " + error;
        return false;
      }
      t_.note("connected to Pupil Capture at " + t_.endpoint_ + ", but no gaze for " + span +
              ": are its eye cameras running?");
      waitingNoted_ = true;
    }
    if (seconds(now - lastSync_) > t_.options_.resyncSeconds) {
      lastSync_ = now;
      if (!syncClock(false)) return false;
    }
    return true;
  }

  void close() {
    batch_.clear();
    decoder_.flush(batch_);
    deliver(batch_);
    if (sub_) {
      try {
        sub_->close();
      } catch (const zmq::error_t&) {
      }
      sub_.reset();
    }
    remote_.close();
  }

 private:
  bool fail(const std::string& why) {
    error = why;
    return false;
  }

  // set: "T <now>" first, so that Pupil's clock follows the session clock. Then the offset that
  // is left, from the quickest of a few "t" round trips (its midpoint is closest to when Pupil
  // read its clock). Later measurements replace the offset only when their round trip is about
  // as quick as the best seen, so one slow reply cannot shift every time stamp.
  bool syncClock(bool set) {
    if (set) {
      if (!remote_.request("T " + formatTime(t_.clock_()))) return fail(remote_.error());
      bestRoundTrip_ = std::numeric_limits<double>::infinity();
    }
    double best = std::numeric_limits<double>::infinity(), offset = 0;
    for (int round = 0; round < std::max(1, t_.options_.syncRounds); ++round) {
      const double sent = t_.clock_();
      const std::optional<std::string> reply = remote_.request("t");
      const double received = t_.clock_();
      if (!reply) return fail(remote_.error());
      const std::optional<double> pupilTime = parseNumber(*reply);
      if (!pupilTime) {
        protocolError = true;
        return fail(t_.endpoint_ + " answered 't' with " + quoted(*reply) + ", not a time: is that Pupil Remote?");
      }
      if (received - sent < best) best = received - sent, offset = *pupilTime - (sent + received) / 2;
    }
    if (set || best <= std::max(2 * bestRoundTrip_, 0.002)) {
      offset_ = offset;
      roundTrip_ = best;
      std::lock_guard<std::mutex> lock(t_.mutex_);
      t_.status_.clockOffsetS = offset_;
      t_.status_.roundTripS = roundTrip_;
    }
    bestRoundTrip_ = std::min(bestRoundTrip_, best);
    return true;
  }

  // Reads what arrived (waiting up to kPollMs for the first); true when samples came.
  bool readData() {
    zmq::pollitem_t item{static_cast<void*>(*sub_), 0, ZMQ_POLLIN, 0};
    try {
      zmq::poll(&item, 1, std::chrono::milliseconds(kPollMs));
    } catch (const zmq::error_t&) {
      return false;  // EINTR: the next cycle polls again
    }
    batch_.clear();
    uint64_t rejected = 0;
    bool pupilNews = false;
    for (int n = 0; n < 2000; ++n) {  // bounded, so commands and probes still get their turn
      zmq::message_t topic, payload;
      if (!sub_->recv(topic, zmq::recv_flags::dontwait)) break;
      bool hasPayload = topic.more() && sub_->recv(payload, zmq::recv_flags::dontwait).has_value();
      for (bool more = hasPayload && payload.more(); more;) {  // extra frames (images): not ours
        zmq::message_t extra;
        more = sub_->recv(extra, zmq::recv_flags::dontwait).has_value() && extra.more();
      }
      if (!hasPayload) {
        ++rejected;
        continue;
      }
      const std::string_view name(static_cast<const char*>(topic.data()), topic.size());
      if (name.rfind("notify.", 0) == 0) {
        takeCalibrationNotice(payload);
        continue;
      }
      const PupilDecoder::Result r = decoder_.decode(name, payload.data(), payload.size(), offset_, batch_);
      if (r == PupilDecoder::Result::Invalid) ++rejected;
      if (name.rfind("pupil.", 0) == 0) pupilNews = true;
    }
    const auto now = SteadyClock::now();
    if (pupilNews) lastPupil_ = now;
    else if (seconds(now - lastPupil_) > kHoldPupilS) decoder_.flush(batch_);
    if (rejected) {
      std::lock_guard<std::mutex> lock(t_.mutex_);
      t_.status_.rejected += rejected;
    }
    return deliver(batch_);
  }

  // Checks the times against the session clock and hands the samples out.
  bool deliver(sim::GazeBatch& batch) {
    if (batch.empty()) return false;
    const double now = t_.clock_(), limit = t_.options_.maxClockErrorS;
    uint64_t rejected = 0, gaze = 0, pupil = 0;
    double last = NAN;
    for (const sim::GazeSample& s : batch.gaze) {
      if (!(std::abs(s.time - now) <= limit)) {
        ++rejected;
        continue;
      }
      t_.samples_.push(s);
      ++gaze;
      last = std::isnan(last) ? s.time : std::max(last, s.time);
    }
    for (const sim::PupilSample& s : batch.pupil) {
      if (!(std::abs(s.time - now) <= limit)) {
        ++rejected;
        continue;
      }
      t_.samples_.push(s);
      ++pupil;
    }
    std::lock_guard<std::mutex> lock(t_.mutex_);
    t_.status_.gazeSamples += gaze;
    t_.status_.pupilSamples += pupil;
    t_.status_.rejected += rejected;
    if (!std::isnan(last)) t_.status_.lastSampleTime = last;
    return gaze + pupil > 0;
  }

  // Brings Pupil Capture's own recording to what startRecording()/stopRecording() asked for;
  // after a reconnect a wanted recording is asked for again (a restarted Capture lost it).
  bool sendRecordingCommands() {
    bool wanted;
    std::string name;
    {
      std::lock_guard<std::mutex> lock(t_.mutex_);
      wanted = t_.recordingWanted_;
      name = t_.recordingName_;
    }
    const bool running = t_.remoteRecording_;
    std::string command;
    if (wanted && (!running || !told_ || name != t_.remoteName_)) command = name.empty() ? "R" : "R " + name;
    else if (!wanted && running) command = "r";
    if (command.empty()) return true;
    // Another name while recording: stop the old one first.
    if (command[0] == 'R' && running && told_ && name != t_.remoteName_ && !remote_.request("r"))
      return fail(remote_.error());
    if (!remote_.request(command)) return fail(remote_.error());
    t_.remoteRecording_ = wanted;
    t_.remoteName_ = name;
    told_ = true;
    std::lock_guard<std::mutex> lock(t_.mutex_);
    t_.status_.recording = wanted;
    return true;
  }

  // Sends the calibration's queued notifications in order. A refusal fails the calibration (the
  // connection is fine); no answer fails it and loses the connection (as any request).
  bool sendCalibrationSteps() {
    for (;;) {
      CalibrationStep step;
      uint64_t generation;
      {
        std::lock_guard<std::mutex> lock(t_.mutex_);
        if (t_.calibrationSteps_.empty()) return true;
        step = std::move(t_.calibrationSteps_.front());
        t_.calibrationSteps_.pop_front();
        generation = t_.calibrationGeneration_;
      }
      std::vector<PupilNotification> out;
      if (step.kind == CalibrationStep::Kind::Start) {
        // The references go out in Pupil time: measure the offset afresh with "t".
        if (!syncClock(false)) {
          failCalibration(generation, CalibrationFailure::NoAnswer, "no answer from Pupil Capture to 't' before the calibration (" + error + ")");
          return false;
        }
        out = {startPluginNotification(t_.options_.calibrationPlugin), shouldStartNotification(step.setup)};
      } else if (step.kind == CalibrationStep::Kind::References) {
        out = {referenceNotification(step.references, offset_)};
      } else {
        out = {shouldStopNotification()};
      }
      for (const PupilNotification& n : out) {
        const std::optional<std::string> reply = remote_.notify(n.subject, n.payload);
        if (!reply) {
          failCalibration(generation, CalibrationFailure::NoAnswer, "no answer from Pupil Capture to " + n.subject + " (" + remote_.error() + ")");
          return fail(remote_.error());
        }
        if (!notificationAccepted(*reply)) {
          failCalibration(generation, CalibrationFailure::Refused, "Pupil Capture refused " + n.subject + " (it answered " + quoted(*reply) +
                                          "); check that its Pupil Remote and the " + t_.options_.calibrationPlugin +
                                          " plugin are available, then calibrate again");
          return true;
        }
      }
      std::lock_guard<std::mutex> lock(t_.mutex_);
      if (generation != t_.calibrationGeneration_) continue;  // a newer calibration replaced it
      CalibrationStatus& c = t_.status_.calibration;
      if (step.kind == CalibrationStep::Kind::References) c.referencesSent += 2 * step.references.size();
      if (step.kind == CalibrationStep::Kind::Stop && c.state == CalibrationState::Running) {
        c.state = CalibrationState::Computing;
        c.message = "sent " + std::to_string(c.referencesSent) + " reference points to Pupil Capture's " +
                    t_.options_.calibrationPlugin + "; it fits the gaze mapping";
      }
    }
  }

  void failCalibration(uint64_t generation, CalibrationFailure failure, const std::string& why) {
    std::lock_guard<std::mutex> lock(t_.mutex_);
    if (generation == t_.calibrationGeneration_) t_.failCalibrationLocked(failure, why);
  }

  // notify.calibration.successful / .failed from Pupil (other subjects: started, stopped...).
  void takeCalibrationNotice(const zmq::message_t& payload) {
    const std::optional<CalibrationNotice> notice = readCalibrationNotice(payload.data(), payload.size());
    if (!notice) return;
    std::lock_guard<std::mutex> lock(t_.mutex_);
    CalibrationStatus& c = t_.status_.calibration;
    if (c.state != CalibrationState::Running && c.state != CalibrationState::Computing) return;
    if (notice->succeeded) {
      c.state = CalibrationState::Succeeded;
      c.message = "Pupil Capture calibrated its gaze mapping from " + std::to_string(c.referencesSent) + " reference points";
    } else {
      t_.failCalibrationLocked(CalibrationFailure::TrackerFailed, "Pupil Capture's calibration failed: " + notice->reason +
                               " (check the eye cameras' pupil detection and the headset's fit, then calibrate again)");
    }
  }

  PupilTracker& t_;
  zmq::context_t& context_;
  PupilRemote remote_;
  std::unique_ptr<zmq::socket_t> sub_;
  PupilDecoder decoder_;
  sim::GazeBatch batch_;
  int subPort_ = 0;
  double offset_ = 0, roundTrip_ = 0, bestRoundTrip_ = std::numeric_limits<double>::infinity();
  SteadyClock::time_point lastData_, lastProbe_, lastSync_, lastPupil_;
  bool waitingNoted_ = false;
  bool told_ = false;  // a recording command was sent on this connection
};

PupilTracker::PupilTracker(PupilOptions options) : options_(std::move(options)) {
  endpoint_ = "tcp://" + options_.host + ":" + std::to_string(options_.port);
  status_.endpoint = endpoint_;
  status_.message = "not started";
}

PupilTracker::~PupilTracker() { stop(); }

std::string PupilTracker::describe() const { return "Pupil Capture at " + endpoint_; }

void PupilTracker::start(SessionClock clock) {
  if (thread_.joinable() || !clock) return;
  clock_ = std::move(clock);
  stop_.store(false);
  setState(TrackerState::Connecting, "connecting to Pupil Remote at " + endpoint_);
  thread_ = std::thread([this] { run(); });
}

void PupilTracker::stop() {
  if (!thread_.joinable()) return;
  stop_.store(true);
  thread_.join();
  {
    // A deliberate stop abandons a calibration (what was not sent yet is never sent).
    std::lock_guard<std::mutex> lock(mutex_);
    ++calibrationGeneration_;
    calibrationSteps_.clear();
    status_.calibration = CalibrationStatus{};
  }
  setState(TrackerState::Stopped, "stopped");
}

TrackerStatus PupilTracker::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  TrackerStatus s = status_;
  s.dropped = samples_.dropped();
  return s;
}

void PupilTracker::takeSamples(sim::GazeBatch& out) { samples_.takeInto(out); }

void PupilTracker::startRecording(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  recordingWanted_ = true;
  // One line on the wire: Pupil takes the rest of the line as the folder name.
  recordingName_.clear();
  for (char c : name) recordingName_ += (c == '\n' || c == '\r') ? ' ' : c;
}

void PupilTracker::stopRecording() {
  std::lock_guard<std::mutex> lock(mutex_);
  recordingWanted_ = false;
}

void PupilTracker::startCalibration(const CalibrationSetup& setup) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++calibrationGeneration_;
  calibrationSteps_.clear();
  status_.calibration = CalibrationStatus{};
  if (status_.state != TrackerState::Connected) {
    failCalibrationLocked(CalibrationFailure::NotConnected, "not connected to Pupil Capture at " + endpoint_ + " (" + status_.message + ")");
    return;
  }
  status_.calibration.state = CalibrationState::Running;
  status_.calibration.message = "calibrating with Pupil Capture's " + options_.calibrationPlugin;
  calibrationSteps_.push_back({CalibrationStep::Kind::Start, setup, {}});
}

void PupilTracker::addCalibrationReferences(const std::vector<CalibrationReference>& references) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_.calibration.state != CalibrationState::Running || references.empty()) return;
  calibrationSteps_.push_back({CalibrationStep::Kind::References, {}, references});
}

void PupilTracker::stopCalibration() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_.calibration.state != CalibrationState::Running) return;
  calibrationSteps_.push_back({CalibrationStep::Kind::Stop, {}, {}});
}

void PupilTracker::failCalibrationLocked(CalibrationFailure failure, const std::string& why) {
  calibrationSteps_.clear();
  status_.calibration.state = CalibrationState::Failed;
  status_.calibration.failure = failure;
  status_.calibration.message = why;
}

void PupilTracker::setState(TrackerState state, const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (state == TrackerState::Connected) ++status_.connects;
  status_.state = state;
  status_.message = message;
}

void PupilTracker::note(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_.message = message;
}

void PupilTracker::run() {
  pthread_setname_np(pthread_self(), "fivrs-pupil");
  zmq::context_t context(1);
  bool everConnected = false;
  int attempts = 0;
  const std::string hint = "; is Pupil Capture running, with Pupil Remote on port " + std::to_string(options_.port) + "?";
  const auto retry = std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(options_.retrySeconds));
  while (!stop_.load()) {
    const auto attemptStart = SteadyClock::now();
    {
      Connection session(*this, context);
      if (session.open()) {
        everConnected = true;
        attempts = 0;
        setState(TrackerState::Connected, session.connectedMessage());
        while (!stop_.load() && session.service()) {
        }
        session.close();
        if (stop_.load()) break;
        {
          // Pupil Capture lost what it was still being sent (or is gone): this calibration cannot
          // finish. One that was all sent (Computing) may have been fitted: its result is unknown.
          std::lock_guard<std::mutex> lock(mutex_);
          if (status_.calibration.state == CalibrationState::Running)
            failCalibrationLocked(CalibrationFailure::NoAnswer, "lost Pupil Capture during the calibration (" + session.error + "); calibrate again when it is back");
        }
        setState(TrackerState::Reconnecting, "lost Pupil Capture at " + endpoint_ + " (" + session.error +
                                                 "); retrying every " + std::to_string(int(options_.retrySeconds + 0.5)) + " s");
        continue;  // a first attempt at once: a short hiccup may be over already
      }
      session.close();
      if (stop_.load()) break;
      ++attempts;
      const std::string what = session.error + " (attempt " + std::to_string(attempts) + ")";
      if (session.protocolError) setState(TrackerState::Failed, what + "; retrying");
      else setState(everConnected ? TrackerState::Reconnecting : TrackerState::Connecting, what + hint);
    }
    // The next attempt one retry interval after this one started, in slices so stop() is quick.
    while (!stop_.load() && SteadyClock::now() - attemptStart < retry)
      std::this_thread::sleep_for(std::chrono::milliseconds(kPollMs));
  }
}

}  // namespace fivrs::eyetracking::pupil
