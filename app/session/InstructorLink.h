#pragma once
// What the supervising instructor does to a running session through the control protocol: see
// what the trainee sees (the live mirror: MirrorFrame.h, taken on the GPU right after each
// presented frame, at most max_hz), send a message that appears in the trainee's HUD, and pause or
// resume drilling. ImmersiveSession forwards the commands, the frames and the HUD to it.
#include <QElapsedTimer>
#include <QJsonObject>
#include <QObject>
#include <QString>

#include <functional>

#include "MirrorFrame.h"
#include "SessionHud.h"

namespace fivrs {
class DrillSession;
class View3DWidget;
}  // namespace fivrs

namespace fivrs::session {

class InstructorLink : public QObject {
  Q_OBJECT
 public:
  // `send` delivers a message to the workstation (the control channel); `clock` is the session's.
  InstructorLink(DrillSession* drill, std::function<void(const QJsonObject&)> send, std::function<double()> clock,
                 QObject* parent = nullptr);

  // The commands mirror {on, key, max_hz, max_width}, message {text, seconds} and pause {on}:
  // true when `command` is one of them, with the reply in *ok and *text.
  bool handle(const QString& command, const QJsonObject& arguments, bool* ok, QString* text);

  // After each presented frame, with its context current (View3DWidget::frameRendered).
  void onFrame(View3DWidget* view);
  // Adds the instructor's message and the pause to what the HUD shows.
  void decorate(HudState& hud) const;
  // For the heartbeat: {paused, instructor_message, mirror {frames, hz}}.
  QJsonObject status() const;
  bool paused() const { return paused_; }
  // A new trial restarts the drill session: the pause must hold across it.
  void applyPause();

 private:
  QString currentMessage() const;

  DrillSession* drill_;
  std::function<void(const QJsonObject&)> send_;
  std::function<double()> clock_;
  MirrorWriter mirror_;
  QString key_;  // the segment's, named in each mirror_frame
  int maxWidth_ = 640;
  double minIntervalMs_ = 100.0;
  QElapsedTimer sinceFrame_, rateClock_;
  uint64_t framesAtRate_ = 0;
  double mirrorHz_ = 0.0;
  QString message_;
  QElapsedTimer messageClock_;
  double messageSeconds_ = 10.0;
  bool paused_ = false;
};

}  // namespace fivrs::session
