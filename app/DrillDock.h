#pragma once
// The Drill dock: start/stop a drilling session on the active data set, mount a burr, set the
// drill speed (without a pedal), critical margin and virtual fixture, switch the drill on and
// off, undo a stroke, reset, save the drilled anatomy; live force, removed volume, nearest
// critical structure, loop rate and the session's events. A thin view on DrillSession.
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSlider;

namespace fivrs {

class DrillSession;
class DrillSoundPlayer;

class DrillDock : public QWidget {
  Q_OBJECT
 public:
  DrillDock(DrillSession* session, DrillSoundPlayer* sound, QWidget* parent = nullptr);

  QPushButton* startButton() const { return start_; }
  QPushButton* drillButton() const { return drill_; }
  QComboBox* burrSize() const { return size_; }
  QComboBox* burrType() const { return type_; }
  QLabel* forceLabel() const { return forceText_; }
  QLabel* removedLabel() const { return removed_; }
  QLabel* warningLabel() const { return warning_; }
  QLabel* noticeLabel() const { return notice_; }
  QListWidget* log() const { return log_; }
  QCheckBox* recordBox() const { return record_; }
  QLineEdit* recordFolder() const { return folder_; }

 signals:
  // The user asked to save the drilled anatomy (the window shows the file dialog).
  void saveRequested();

 private:
  void onActiveChanged(bool active);
  void onStateUpdated();
  void applyBurr();
  void applyParameters();
  void applyRecording();
  void appendLog(const QString& text);

  DrillSession* session_;
  DrillSoundPlayer* sound_;
  QPushButton* start_;
  QPushButton* drill_;
  QComboBox* size_;
  QComboBox* type_;
  QSlider* speed_;
  QDoubleSpinBox* margin_;
  QCheckBox* fixture_;
  QCheckBox* ctDensity_;  // DrillParameters::hardnessFromCt
  QCheckBox* irrigation_;  // DrillInput::irrigation, through the session's input mixer
  QLabel* temperature_;
  QDoubleSpinBox* distanceFixture_;  // DrillParameters::distanceFixtureMm (0: off)
  QCheckBox* mute_;
  QCheckBox* record_;
  QLineEdit* folder_;
  QLineEdit* participant_;
  QProgressBar* force_;
  QLabel* forceText_;
  QLabel* removed_;
  QLabel* nearest_;
  QLabel* loop_;
  QLabel* warning_;
  QLabel* notice_ = nullptr;  // no critical structures known
  QPushButton* undo_;
  QPushButton* reset_;
  QPushButton* save_;
  QListWidget* log_;
};

}  // namespace fivrs
