#include "InstructorPanel.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "SessionSupervisor.h"

namespace fivrs {

InstructorPanel::InstructorPanel(SessionSupervisor* supervisor, QWidget* parent)
    : QWidget(parent), supervisor_(supervisor) {
  mirrorToggle_ = new QCheckBox(tr("Show what the trainee sees"), this);
  mirrorToggle_->setChecked(true);
  mirrorToggle_->setToolTip(tr("The session's view (in a headset: the left eye before the lens warp), at up to 10 Hz"));
  view_ = new QLabel(this);
  view_->setMinimumSize(240, 180);
  view_->setAlignment(Qt::AlignCenter);
  view_->setStyleSheet("background: #202020; color: #a0a0a0");
  view_->setText(tr("No session"));
  info_ = new QLabel(this);
  message_ = new QLineEdit(this);
  message_->setPlaceholderText(tr("Message for the trainee's headset"));
  send_ = new QPushButton(tr("Send"), this);
  pause_ = new QPushButton(tr("Pause drilling"), this);
  pause_->setCheckable(true);
  pause_->setToolTip(tr("The burr stops and cannot be started until you resume"));

  auto* messageRow = new QHBoxLayout;
  messageRow->addWidget(message_, 1);
  messageRow->addWidget(send_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(mirrorToggle_);
  layout->addWidget(view_, 1);
  layout->addWidget(info_);
  layout->addLayout(messageRow);
  layout->addWidget(pause_);

  connect(mirrorToggle_, &QCheckBox::toggled, this, &InstructorPanel::applyMirror);
  connect(supervisor_, &SessionSupervisor::stateChanged, this, &InstructorPanel::onRunningChanged);
  connect(supervisor_, &SessionSupervisor::mirrorFrame, this, &InstructorPanel::onFrame);
  connect(supervisor_, &SessionSupervisor::statusUpdated, this, &InstructorPanel::onStatus);
  auto send = [this] {
    if (supervisor_->sendMessage(message_->text()) >= 0) message_->clear();
  };
  connect(send_, &QPushButton::clicked, this, send);
  connect(message_, &QLineEdit::returnPressed, this, send);
  connect(pause_, &QPushButton::toggled, this, [this](bool on) {
    pause_->setText(on ? tr("Resume drilling") : tr("Pause drilling"));
    supervisor_->setPaused(on);
  });
  onRunningChanged();
}

bool InstructorPanel::sessionConnected() const {
  // A session that is slow to answer (Hung) is still the same session: its mirror goes on.
  return supervisor_->state() == SessionSupervisor::State::Running || supervisor_->state() == SessionSupervisor::State::Hung;
}

void InstructorPanel::onRunningChanged() {
  const bool connected = sessionConnected();
  for (QWidget* w : {static_cast<QWidget*>(message_), static_cast<QWidget*>(send_), static_cast<QWidget*>(pause_)})
    w->setEnabled(connected);
  if (!connected) {
    mirroring_ = false;
    view_->setPixmap({});
    view_->setText(supervisor_->running() ? tr("Connecting…") : tr("No session"));
    info_->clear();
    if (!supervisor_->running() && pause_->isChecked()) {
      const QSignalBlocker block(pause_);
      pause_->setChecked(false);
      pause_->setText(tr("Pause drilling"));
    }
    return;
  }
  if (mirroring_) return;  // back from Hung: nothing to redo
  applyMirror();
  if (pause_->isChecked()) supervisor_->setPaused(true);  // a restarted session keeps the pause
}

void InstructorPanel::applyMirror() {
  const bool connected = sessionConnected();
  if (mirrorToggle_->isChecked() && connected && !mirroring_) {
    mirroring_ = supervisor_->startMirror();
    view_->setText(tr("Waiting for the first frame…"));
  } else if (!mirrorToggle_->isChecked() && mirroring_) {
    supervisor_->stopMirror();
    mirroring_ = false;
    view_->setPixmap({});
    view_->setText(tr("Mirror off"));
  }
}

void InstructorPanel::onFrame(const QImage& frame, qint64, qint64 delayMs) {
  if (!mirroring_) return;
  ++framesShown_;
  delayMs_ = delayMs;
  view_->setPixmap(QPixmap::fromImage(frame).scaled(view_->size(), Qt::KeepAspectRatio, Qt::SmoothTransformation));
}

void InstructorPanel::onStatus() {
  const SessionSupervisor::Status& s = supervisor_->status();
  QString text = mirroring_ ? tr("Mirror: %1 frames/s, %2 ms behind").arg(s.mirrorHz, 0, 'f', 1).arg(delayMs_) : QString();
  if (s.paused) text += (text.isEmpty() ? "" : "  ") + tr("Drilling paused");
  if (!s.instructorMessage.isEmpty()) text += (text.isEmpty() ? "" : "  ") + tr("Shown: \"%1\"").arg(s.instructorMessage);
  info_->setText(text);
}

}  // namespace fivrs
