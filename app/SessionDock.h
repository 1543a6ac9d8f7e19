#pragma once
// The Session dock: set up an immersive drilling session (participant pseudonym, anatomy from
// the loaded data sets, burr set, output and screen, headset profile, recording folder, eye
// tracker), start and stop it as its own process, and watch it: state, frame rate, haptic rate,
// recording size, warnings, and its log. Commands go over the supervision socket; a crash or a
// hang is reported here and the session can be started again. A thin view on SessionSupervisor.
#include <QWidget>

#include "app/session/SessionOptions.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace fivrs {

class InstructorPanel;

class Document;
class SessionSupervisor;

class SessionDock : public QWidget {
  Q_OBJECT
 public:
  SessionDock(Document* document, SessionSupervisor* supervisor, QWidget* parent = nullptr);

  // The options the form describes, with the chosen data set as a path the session can load
  // (written to a temporary .seg.nrrd when it is not one file). Nothing, with *error, when the
  // form is incomplete.
  std::optional<session::SessionOptions> options(QString* error) const;

  QPushButton* startButton() const { return start_; }
  QPushButton* stopButton() const { return stop_; }
  QLabel* stateLabel() const { return state_; }
  QLabel* statusLabel() const { return live_; }
  QLabel* eyeTrackerLabel() const { return eyes_; }
  QLabel* nearestLabel() const { return nearest_; }
  InstructorPanel* instructorPanel() const { return instructor_; }
  QPushButton* calibrateButton() const { return calibrate_; }
  QPlainTextEdit* log() const { return log_; }
  QLineEdit* participant() const { return participant_; }
  QLineEdit* recordFolder() const { return folder_; }
  QComboBox* output() const { return output_; }
  QCheckBox* recordCameras() const { return cameras_; }
  QCheckBox* muteSound() const { return mute_; }
  QComboBox* cameraCompression() const { return cameraCompression_; }
  QComboBox* burr() const { return startBurr_; }

 private:
  void refreshDatasets();
  void refreshScreens();
  void onStart();
  void onStateChanged();
  void onStatus();
  void chooseProfile();
  void appendLog(const QString& line);

  Document* document_;
  SessionSupervisor* supervisor_;
  QLineEdit* participant_;
  QComboBox* anatomy_;
  QCheckBox* burrs_[4];
  QComboBox* startBurr_;
  QComboBox* output_;
  QComboBox* screen_;
  QComboBox* profile_;
  QCheckBox* record_;
  QCheckBox* cameras_;
  QCheckBox* mute_;
  bool wasConnected_ = false;  // the session was in State::Running at the last state change
  QComboBox* cameraCompression_;
  QLineEdit* folder_;
  QLineEdit* eyeTracker_;
  QPushButton* start_;
  QPushButton* stop_;
  QPushButton* recordToggle_;
  QPushButton* reset_;
  QPushButton* calibrate_;
  QLabel* eyes_;
  QLabel* state_;
  QLabel* live_;
  QLabel* warning_;
  QLabel* nearest_;  // the nearest critical structure, coloured by distance
  InstructorPanel* instructor_;
  QPlainTextEdit* log_;
};

}  // namespace fivrs
