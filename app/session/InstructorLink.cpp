#include "InstructorLink.h"

#include <QImage>

#include <algorithm>

#include "ControlProtocol.h"
#include "app/drilling/DrillSession.h"
#include "widgets/View3DWidget.h"

namespace fivrs::session {

namespace {
// The largest mirror frame: 1280 x 1024 RGB (the dock shows it smaller).
constexpr int kMaxMirrorWidth = 1280, kMaxMirrorHeight = 1024;
}  // namespace

InstructorLink::InstructorLink(DrillSession* drill, std::function<void(const QJsonObject&)> send,
                               std::function<double()> clock, QObject* parent)
    : QObject(parent), drill_(drill), send_(std::move(send)), clock_(std::move(clock)) {}

bool InstructorLink::handle(const QString& command, const QJsonObject& c, bool* ok, QString* text) {
  if (command == command::kMirror) {
    if (!c.value("on").toBool(true)) {
      mirror_.close();
      *ok = true;
      *text = tr("Mirror stopped.");
      return true;
    }
    const QString key = c.value("key").toString();
    if (key.isEmpty()) {
      *ok = false;
      *text = tr("mirror needs the key of its shared memory");
      return true;
    }
    maxWidth_ = std::clamp(c.value("max_width").toInt(640), 64, kMaxMirrorWidth);
    minIntervalMs_ = 1000.0 / std::clamp(c.value("max_hz").toDouble(10.0), 1.0, 60.0);
    QString error;
    *ok = mirror_.create(key, kMaxMirrorWidth * kMaxMirrorHeight * 3, &error);
    key_ = *ok ? key : QString();
    *text = *ok ? tr("Mirroring to the workstation at up to %1 Hz.").arg(1000.0 / minIntervalMs_, 0, 'f', 0) : error;
    sinceFrame_.invalidate();
    rateClock_.start();
    framesAtRate_ = 0;
    return true;
  }
  if (command == command::kMessage) {
    message_ = c.value("text").toString().left(200);
    messageSeconds_ = std::clamp(c.value("seconds").toDouble(10.0), 1.0, 600.0);
    messageClock_.start();
    *ok = true;
    *text = message_.isEmpty() ? tr("Instructor message cleared.") : tr("Instructor message shown: %1").arg(message_);
    return true;
  }
  if (command == command::kPause) {
    paused_ = c.value("on").toBool(true);
    applyPause();
    *ok = true;
    *text = paused_ ? tr("Drilling paused by the instructor.") : tr("Drilling resumed.");
    return true;
  }
  return false;
}

void InstructorLink::applyPause() {
  sim::DrillParameters p = drill_->parameters();
  if (p.paused == paused_) return;
  p.paused = paused_;
  drill_->setParameters(p);
}

void InstructorLink::onFrame(View3DWidget* view) {
  if (!mirror_.active() || (sinceFrame_.isValid() && sinceFrame_.elapsed() < minIntervalMs_)) return;
  sinceFrame_.start();
  const QImage frame = view->captureMirror(maxWidth_);
  if (frame.isNull() || frame.height() > kMaxMirrorHeight) return;
  if (!mirror_.write(frame.width(), frame.height(), frame.constBits(), int(frame.bytesPerLine()), clock_())) return;
  send_({{"type", "mirror_frame"},
         {"key", key_},
         {"seq", qint64(mirror_.written())},
         {"width", frame.width()},
         {"height", frame.height()}});
  if (rateClock_.elapsed() >= 1000) {
    mirrorHz_ = double(mirror_.written() - framesAtRate_) * 1000.0 / double(rateClock_.restart());
    framesAtRate_ = mirror_.written();
  }
}

QString InstructorLink::currentMessage() const {
  if (message_.isEmpty() || !messageClock_.isValid() || messageClock_.elapsed() > messageSeconds_ * 1000.0) return {};
  return message_;
}

void InstructorLink::decorate(HudState& hud) const {
  hud.instructor = currentMessage();
  if (paused_) hud.status = tr("Drilling paused by the instructor");
}

QJsonObject InstructorLink::status() const {
  return {{"paused", paused_},
          {"instructor_message", currentMessage()},
          {"mirror", QJsonObject{{"frames", qint64(mirror_.written())}, {"hz", mirrorHz_}, {"on", mirror_.active()}}}};
}

}  // namespace fivrs::session
