#pragma once
// The small versioned protocol the workstation supervises a fivrs-session process with, over a
// local socket (QLocalSocket). One JSON object per line, UTF-8, each with a "type":
//
//   session -> workstation
//     hello      {protocol, pid, software_version}            first message after connecting
//     heartbeat  {seq, time_s, frame_hz, haptic_hz, worst_tick_us, drill_on, burr, recording,
//                 recording_bytes, recording_files, warning, status, eye_tracker {state,
//                 message, gaze_samples, calibrating, tracker_calibration (none, running,
//                 computing, succeeded, failed), calibration_message (when failed),
//                 validation_deg}, sound {available, muted, reason}}  every 250 ms
//     reply      {id, ok, message}                              to every command
//     log        {text}                                         what the session's log says
//     mirror_frame {key, seq, width, height}                    a mirror frame is in the shared memory
//     bye        {files}                                        the session ends cleanly
//   workstation -> session
//     welcome    {protocol}                 the workstation speaks this version; else:
//     error      {message}                  and the connection is closed
//     command    {id, command, ...}         command = start_recording {folder, participant},
//                                           stop_recording, reset, undo, burr {burr_mm,
//                                           burr_type}, calibrate, mute {on}, stop, mirror, message, pause
//
// Heartbeats come from the session's GUI thread, so a hung render loop is as silent as a crash.
// The protocol version changes when a message's meaning changes; new optional fields do not.
#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <optional>

namespace fivrs::session {

inline constexpr int kProtocolVersion = 1;
// The workstation declares a session hung after this long without a message (detected within
// kHungAfterMs + one watchdog period, well inside the 2 s the issue asks for).
inline constexpr int kHeartbeatIntervalMs = 250;
inline constexpr int kHungAfterMs = 1500;
// A line longer than this is not a message: the peer is not speaking the protocol.
inline constexpr int kMaxLineBytes = 1 << 20;

namespace command {
inline constexpr const char* kStartRecording = "start_recording";
inline constexpr const char* kStopRecording = "stop_recording";
inline constexpr const char* kReset = "reset";
inline constexpr const char* kUndo = "undo";
inline constexpr const char* kBurr = "burr";
inline constexpr const char* kStop = "stop";
inline constexpr const char* kCalibrate = "calibrate";  // the eye tracker's calibration sequence
inline constexpr const char* kMute = "mute";  // {on: bool}: the drill sound and warning cue
// The instructor (InstructorLink.h): mirror {on, key, max_hz, max_width}, message {text, seconds},
// pause {on}. While mirroring, the session sends mirror_frame {key, seq, width, height} after each
// frame it put into the shared memory `key` (MirrorFrame.h).
inline constexpr const char* kMirror = "mirror";
inline constexpr const char* kMessage = "message";
inline constexpr const char* kPause = "pause";
}  // namespace command

// One message as a line (compact JSON + '\n').
QByteArray encodeMessage(const QJsonObject& message);

// Splits a byte stream into messages. Bytes may arrive in any pieces.
class MessageDecoder {
 public:
  void append(const QByteArray& bytes) { buffer_.append(bytes); }
  // The next complete message, or nothing when none is complete yet. A line that is not a JSON
  // object with a string "type", or that is too long, sets error() and stops decoding.
  std::optional<QJsonObject> next();
  const QString& error() const { return error_; }

 private:
  QByteArray buffer_;
  QString error_;
};

// The message builders both sides use, so field names live in one place.
QJsonObject helloMessage(qint64 pid, const QString& softwareVersion);
QJsonObject welcomeMessage();
QJsonObject errorMessage(const QString& text);
QJsonObject commandMessage(int id, const QString& command, QJsonObject arguments = {});
QJsonObject replyMessage(int id, bool ok, const QString& text);
QJsonObject logMessage(const QString& text);

}  // namespace fivrs::session
