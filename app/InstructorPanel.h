#pragma once
// The instructor's part of the Session dock: what the trainee sees in the headset (the live
// mirror, at up to 10 Hz, over shared memory), a message for the trainee's HUD, and pausing or
// resuming the drill. A thin view on SessionSupervisor's instructor calls.
#include <QWidget>

class QCheckBox;
class QImage;
class QLabel;
class QLineEdit;
class QPushButton;

namespace fivrs {

class SessionSupervisor;

class InstructorPanel : public QWidget {
  Q_OBJECT
 public:
  explicit InstructorPanel(SessionSupervisor* supervisor, QWidget* parent = nullptr);

  // For tests.
  QCheckBox* mirrorToggle() const { return mirrorToggle_; }
  QLabel* mirrorView() const { return view_; }
  QLabel* mirrorInfo() const { return info_; }
  QLineEdit* messageEdit() const { return message_; }
  QPushButton* sendButton() const { return send_; }
  QPushButton* pauseButton() const { return pause_; }
  qint64 framesShown() const { return framesShown_; }
  qint64 lastDelayMs() const { return delayMs_; }

 private:
  bool sessionConnected() const;
  void onRunningChanged();
  void onFrame(const QImage& frame, qint64 seq, qint64 delayMs);
  void onStatus();
  void applyMirror();

  SessionSupervisor* supervisor_;
  QCheckBox* mirrorToggle_;
  QLabel* view_;
  QLabel* info_;
  QLineEdit* message_;
  QPushButton* send_;
  QPushButton* pause_;
  qint64 framesShown_ = 0;
  qint64 delayMs_ = 0;  // of the last frame shown: from the session's copy to here
  bool mirroring_ = false;
};

}  // namespace fivrs
