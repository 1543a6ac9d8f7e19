#pragma once
// The eye tracker in the immersive session: the tracker from its plugin (pupil://HOST:PORT), its
// samples handed to the recorder on the session clock, its connection state noted in the
// recording and shown in the HUD, and the 9-target calibration / validation drawn in the scene
// (a 3D target, so both HMD eyes see it at its depth).
#include <QObject>
#include <QString>
#include <memory>

#include <vtkSmartPointer.h>

#include "CalibrationSequence.h"
#include "plugins/EyeTracker.h"

class vtkActor;
class vtkRenderer;

namespace fivrs {
class DrillSession;
}

namespace fivrs::session {

class EyeTrackingSession : public QObject {
  Q_OBJECT
 public:
  EyeTrackingSession(DrillSession* drill, vtkRenderer* renderer, QObject* parent = nullptr);
  ~EyeTrackingSession() override;

  // Loads the plugin for `url` and starts the tracker on the drilling session's clock. False
  // with *error (the plugin folder, the file, the URL...) when it cannot.
  bool start(const QString& url, QString* error);
  // The drilling restarted (a new trial has a new clock): the tracker reconnects and syncs again.
  void restart();
  void stop();

  // Every frame: samples to the recorder and the calibration, state changes to the log and the
  // recording, the target moved. `verticalFovDeg` and `aspect` describe the view (the HMD eye's
  // in HMD mode) the calibration targets are placed in.
  void poll(double verticalFovDeg, double aspect);
  // Starts the calibration sequence now (also when the tracker first connects).
  void calibrate();

  // One HUD line: the tracker's state, or the calibration's instruction; "" when nothing to say.
  QString hudText() const;
  eyetracking::TrackerStatus status() const;
  const CalibrationSequence& calibration() const { return calibration_; }
  bool calibrationResultKnown() const { return resultKnown_; }
  CalibrationSequence::Result calibrationResult() const { return calibration_.result(); }

 signals:
  void logged(const QString& text);

 private:
  void placeTarget();
  double now() const;

  DrillSession* drill_;
  vtkRenderer* renderer_;
  std::unique_ptr<eyetracking::EyeTracker> tracker_;
  QString url_;
  CalibrationSequence calibration_;
  bool calibrationWanted_ = false, resultKnown_ = false;
  double fovDeg_ = 30, aspect_ = 1;
  eyetracking::TrackerState lastState_ = eyetracking::TrackerState::Stopped;
  uint64_t connectsSeen_ = 0;  // connections noted in the recording
  bool lossNoted_ = false;     // since the last connection
  vtkSmartPointer<vtkActor> target_;
  sim::GazeBatch batch_;
};

}  // namespace fivrs::session
