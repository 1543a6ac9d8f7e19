#include "EyeTrackingSession.h"

#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include "app/drilling/DrillSession.h"
#include "plugins/EyeTrackerLoader.h"
#include "sim/streams/GazeQueue.h"

namespace fivrs::session {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

EyeTrackingSession::EyeTrackingSession(DrillSession* drill, vtkRenderer* renderer, QObject* parent)
    : QObject(parent), drill_(drill), renderer_(renderer) {
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  target_ = vtkSmartPointer<vtkActor>::New();
  target_->SetMapper(mapper);
  // Unlit and saturated: the target must be unmistakable against any anatomy.
  target_->GetProperty()->SetColor(0.1, 1.0, 0.3);
  target_->GetProperty()->SetAmbient(1.0);
  target_->GetProperty()->SetDiffuse(0.0);
  target_->SetVisibility(false);
  target_->SetPickable(false);
  renderer_->AddActor(target_);
}

EyeTrackingSession::~EyeTrackingSession() {
  stop();
  renderer_->RemoveActor(target_);
}

bool EyeTrackingSession::start(const QString& url, QString* error) {
  tracker_ = eyetracking::createEyeTracker(url, error);
  if (!tracker_) return false;
  url_ = url;
  tracker_->start(drill_->sessionClock());
  emit logged(tr("Eye tracker: %1").arg(QString::fromStdString(tracker_->describe())));
  return true;
}

void EyeTrackingSession::restart() {
  if (!tracker_) return;
  tracker_->stop();
  lastState_ = eyetracking::TrackerState::Stopped;
  connectsSeen_ = 0;
  lossNoted_ = false;
  tracker_->start(drill_->sessionClock());
}

void EyeTrackingSession::stop() {
  if (tracker_) tracker_->stop();
}

double EyeTrackingSession::now() const { return drill_->sessionClock()(); }

eyetracking::TrackerStatus EyeTrackingSession::status() const {
  return tracker_ ? tracker_->status() : eyetracking::TrackerStatus{};
}

void EyeTrackingSession::calibrate() {
  calibrationWanted_ = false;
  resultKnown_ = false;
  calibration_.start(now(), fovDeg_, aspect_);
  drill_->noteEvent(sim::SimEventKind::EyeCalibrationStart);
  emit logged(tr("Eye-tracker calibration: look at each green target until it moves."));
}

void EyeTrackingSession::poll(double verticalFovDeg, double aspect) {
  if (!tracker_) return;
  fovDeg_ = verticalFovDeg;
  aspect_ = aspect;
  const eyetracking::TrackerStatus s = tracker_->status();
  using S = eyetracking::TrackerState;
  const auto noteLost = [&] {
    drill_->noteEvent(sim::SimEventKind::EyeTrackerLost);
    emit logged(tr("Eye tracker lost: %1 (the session goes on; it reconnects by itself)").arg(QString::fromStdString(s.message)));
    lossNoted_ = true;
  };
  if (s.state != lastState_ && lastState_ == S::Connected) noteLost();
  // A connection the session has not noted yet. Counted rather than seen as a state change, so a
  // loss and reconnection quicker than one frame still leave both events in the recording.
  if (s.connects > connectsSeen_) {
    if (connectsSeen_ > 0 && !lossNoted_) noteLost();
    connectsSeen_ = s.connects;
    lossNoted_ = false;
    drill_->noteEvent(sim::SimEventKind::EyeTrackerConnected);
    emit logged(tr("Eye tracker connected (clock offset %1 ms, round trip %2 ms).")
                    .arg(s.clockOffsetS * 1000, 0, 'f', 1).arg(s.roundTripS * 1000, 0, 'f', 1));
    // The first connection starts the calibration, as FIVRS did at the start of a session.
    if (s.connects == 1 && calibration_.phase() == CalibrationSequence::Phase::Idle) calibrationWanted_ = true;
  }
  lastState_ = s.state;
  if (calibrationWanted_) calibrate();

  batch_.clear();
  tracker_->takeSamples(batch_);
  if (sim::GazeQueue* recorder = drill_->gazeInput()) recorder->push(batch_);
  for (const sim::GazeSample& g : batch_.gaze) calibration_.addGaze(g);

  const double t = now();
  if (calibration_.advance(t)) {
    if (calibration_.phase() == CalibrationSequence::Phase::Done) {
      resultKnown_ = true;
      const CalibrationSequence::Result r = calibration_.result();
      drill_->noteEvent(sim::SimEventKind::EyeCalibrationResult, r.meanErrorDeg);
      emit logged(r.targetsMeasured
                      ? tr("Eye-tracker validation: %1 deg mean error (worst target %2 deg, %3 of %4 targets measured)")
                            .arg(r.meanErrorDeg, 0, 'f', 2).arg(r.maxErrorDeg, 0, 'f', 2)
                            .arg(r.targetsMeasured).arg(calibration_.targetCount())
                      : tr("Eye-tracker validation: no confident gaze on any target; check the tracker and calibrate again."));
    }
  }
  placeTarget();
}

void EyeTrackingSession::placeTarget() {
  const bool show = calibration_.phase() == CalibrationSequence::Phase::Target;
  target_->SetVisibility(show);
  if (!show) return;
  vtkCamera* c = renderer_->GetActiveCamera();
  double pos[3], dir[3], up[3];
  c->GetPosition(pos);
  c->GetDirectionOfProjection(dir);
  c->GetViewUp(up);
  double right[3] = {dir[1] * up[2] - dir[2] * up[1], dir[2] * up[0] - dir[0] * up[2], dir[0] * up[1] - dir[1] * up[0]};
  const double rl = std::sqrt(right[0] * right[0] + right[1] * right[1] + right[2] * right[2]);
  for (double& v : right) v /= rl;
  const double trueUp[3] = {right[1] * dir[2] - right[2] * dir[1], right[2] * dir[0] - right[0] * dir[2],
                            right[0] * dir[1] - right[1] * dir[0]};
  // At 0.8 x the camera-to-anatomy (focal) distance, through the target's place in the view.
  const double depth = calibration_.options().depthFraction * c->GetDistance();
  const double tanV = std::tan(0.5 * fovDeg_ * kPi / 180.0), tanH = tanV * aspect_;
  const CalibrationSequence::Target& t = calibration_.target();
  double p[3];
  for (int a = 0; a < 3; ++a)
    p[a] = pos[a] + depth * (dir[a] + (2 * t.x - 1) * tanH * right[a] + (2 * t.y - 1) * tanV * trueUp[a]);
  target_->SetPosition(p);
  target_->SetScale(2.0 * depth * std::tan(0.6 * kPi / 180.0));  // the unit-diameter sphere: 1.2 deg across
}

QString EyeTrackingSession::hudText() const {
  if (!tracker_) return {};
  const double t = now();
  switch (calibration_.phase()) {
    case CalibrationSequence::Phase::Countdown:
      return tr("Eye calibration in %1 s: look at the green targets").arg(int(std::ceil(calibration_.secondsLeft(t))));
    case CalibrationSequence::Phase::Target:
      return tr("Look at the target (%1 of %2)").arg(calibration_.targetIndex() + 1).arg(calibration_.targetCount());
    default: break;
  }
  const eyetracking::TrackerStatus s = tracker_->status();
  if (s.state == eyetracking::TrackerState::Connected) return {};
  return tr("Eye tracker %1: %2").arg(eyetracking::trackerStateName(s.state), QString::fromStdString(s.message));
}

}  // namespace fivrs::session
