#pragma once
// The eye tracker in the immersive session: the tracker from its plugin (pupil://HOST:PORT), its
// samples handed to the recorder on the session clock, its connection state noted in the
// recording and shown in the HUD, and the 9-target calibration / validation drawn in the scene
// (a 3D target, so both HMD eyes see it at its depth).
//
// "Calibrate eyes" with a tracker that calibrates itself (Pupil Capture): a calibration pass
// first (its targets' positions and times go to the tracker, target by target, and the tracker
// fits its gaze mapping), then the validation pass measures the new mapping. A tracker that
// cannot calibrate gets the validation pass only. Failures (the tracker refuses or does not
// answer, too few confident pupil samples on the targets, the tracker's fit fails) end the
// calibration: shown in the HUD, logged and recorded as eye_calibration_failed.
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
  // A calibration or validation pass is showing its countdown or targets.
  bool calibrating() const;
  bool calibrationResultKnown() const { return resultKnown_; }
  CalibrationSequence::Result calibrationResult() const { return calibration_.result(); }

 signals:
  void logged(const QString& text);

 private:
  enum class Pass { None, Calibration, Validation };

  void placeTarget();
  double now() const;
  // The finished calibration target's reference points to the tracker.
  void sendReferences(int target);
  // The calibration pass showed its last target: stop, judge, validate.
  void finishCalibrationPass(double t);
  void startValidation(double t, double countdownS);
  void reportValidation();
  // What the tracker says about its calibration, while ours runs.
  void followTrackerCalibration(const eyetracking::CalibrationStatus& c);
  void failCalibration(eyetracking::CalibrationFailure why, const QString& message);
  // The calibration target's depth in the view (scene mm): 0.8 x the camera's focal distance.
  double targetDepth() const;

  DrillSession* drill_;
  vtkRenderer* renderer_;
  std::unique_ptr<eyetracking::EyeTracker> tracker_;
  QString url_;
  CalibrationSequence calibration_;  // the pass running: calibration targets, then validation
  Pass pass_ = Pass::None;
  bool trackerCalibrated_ = false;  // this validation follows the tracker's own calibration
  int referencesQueued_ = 0;        // reference points handed to the tracker in this calibration
  int referencesSentFor_ = 0;       // targets whose reference points went out
  QString failure_;                 // the last calibration failure, shown for a while
  double failureUntil_ = -1;
  bool calibrationWanted_ = false, resultKnown_ = false;
  double fovDeg_ = 30, aspect_ = 1;
  eyetracking::TrackerState lastState_ = eyetracking::TrackerState::Stopped;
  uint64_t connectsSeen_ = 0;  // connections noted in the recording
  bool lossNoted_ = false;     // since the last connection
  vtkSmartPointer<vtkActor> target_;
  sim::GazeBatch batch_;
};

}  // namespace fivrs::session
