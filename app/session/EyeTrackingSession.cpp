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
// A target counts for the calibration with this many confident pupil samples in its settled
// 1.5 s (a 120 Hz tracker gives 180 per eye); the calibration needs this many such targets.
constexpr int kMinConfidentPupils = 30;
constexpr int kMinCalibratedTargets = 7;
constexpr double kValidationCountdownS = 2.0;  // after the calibration: the eyes are on the targets already
constexpr double kFailureShownS = 10.0;        // a failure stays in the HUD this long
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
  // The new trial has a new clock: a calibration or validation running now is abandoned.
  pass_ = Pass::None;
  trackerCalibrated_ = false;
  calibration_.cancel();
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
  failure_.clear();
  const double t = now();
  drill_->noteEvent(sim::SimEventKind::EyeCalibrationStart);
  if (!tracker_->calibrates()) {
    startValidation(t, -1);
    emit logged(tr("Eye-tracker validation: look at each green target until it moves."));
    return;
  }
  pass_ = Pass::Calibration;
  trackerCalibrated_ = false;
  referencesQueued_ = 0;
  referencesSentFor_ = 0;
  calibration_.start(t, fovDeg_, aspect_);
  // The view the targets are shown in, as normalised positions of a 1000 px high frame at the
  // eye view's aspect (hmd-eyes sends 1000 x 1000; the aspect keeps Pupil's fit isotropic).
  eyetracking::CalibrationSetup setup;
  setup.frameHeight = 1000;
  setup.frameWidth = int(std::lround(1000 * aspect_));
  tracker_->startCalibration(setup);
  emit logged(tr("Eye-tracker calibration with %1: look at each green target until it moves.")
                  .arg(QString::fromStdString(tracker_->describe())));
}

bool EyeTrackingSession::calibrating() const {
  return calibration_.phase() == CalibrationSequence::Phase::Countdown ||
         calibration_.phase() == CalibrationSequence::Phase::Target;
}

void EyeTrackingSession::startValidation(double t, double countdownS) {
  pass_ = Pass::Validation;
  calibration_.start(t, fovDeg_, aspect_, countdownS);
}

double EyeTrackingSession::targetDepth() const {
  return calibration_.options().depthFraction * renderer_->GetActiveCamera()->GetDistance();
}

void EyeTrackingSession::sendReferences(int target) {
  if (target < 0 || target >= calibration_.targetCount()) return;
  // One reference point per 1/60 s of the settled window: the target was there all that time
  // (hmd-eyes sends one per rendered frame; a slow frame rate must not starve Pupil's fit).
  double from = 0, to = 0;
  calibration_.referenceWindow(target, &from, &to);
  const CalibrationSequence::Target p = CalibrationSequence::targets(calibration_.options().extent)[std::size_t(target)];
  const double depth = targetDepth(), tanV = calibration_.tanHalfVertical(), tanH = tanV * calibration_.aspect();
  std::vector<eyetracking::CalibrationReference> refs;
  const int count = int(std::floor((to - from) * 60 + 1e-6));
  for (int n = 0; n < count; ++n) {
    eyetracking::CalibrationReference r;
    r.time = from + n / 60.0;
    r.normX = p.x;
    r.normY = p.y;
    r.mm[0] = (2 * p.x - 1) * tanH * depth;
    r.mm[1] = (2 * p.y - 1) * tanV * depth;
    r.mm[2] = depth;
    refs.push_back(r);
  }
  tracker_->addCalibrationReferences(refs);
  referencesQueued_ += int(refs.size());
}

void EyeTrackingSession::finishCalibrationPass(double t) {
  // Stopped in every case: Pupil's HMD plugin would otherwise stay active and ignore the next
  // calibration's start.
  tracker_->stopCalibration();
  const int seen = calibration_.targetsWithConfidentPupils(kMinConfidentPupils);
  if (seen < kMinCalibratedTargets) {
    failCalibration(eyetracking::CalibrationFailure::FewSamples,
                    tr("only %1 of %2 targets had confident pupil data (blinks, eye cameras, the headset's fit?); "
                       "calibrate again")
                        .arg(seen).arg(calibration_.targetCount()));
    return;
  }
  const eyetracking::CalibrationStatus c = tracker_->status().calibration;
  if (c.state == eyetracking::CalibrationState::Failed) return followTrackerCalibration(c);
  trackerCalibrated_ = true;
  drill_->noteEvent(sim::SimEventKind::EyeCalibrationSent, referencesQueued_);
  emit logged(tr("Eye-tracker calibration sent (%1 of %2 targets with confident pupil data); now checking it: look at the targets again.")
                  .arg(seen).arg(calibration_.targetCount()));
  startValidation(t, kValidationCountdownS);
}

void EyeTrackingSession::followTrackerCalibration(const eyetracking::CalibrationStatus& c) {
  if (pass_ == Pass::None || (pass_ == Pass::Validation && !trackerCalibrated_)) return;
  if (c.state == eyetracking::CalibrationState::Failed)
    failCalibration(c.failure, QString::fromStdString(c.message));
}

void EyeTrackingSession::failCalibration(eyetracking::CalibrationFailure why, const QString& message) {
  pass_ = Pass::None;
  trackerCalibrated_ = false;
  calibration_.cancel();
  failure_ = message;
  failureUntil_ = now() + kFailureShownS;
  drill_->noteEvent(sim::SimEventKind::EyeCalibrationFailed, double(int(why)));
  emit logged(tr("Eye-tracker calibration failed: %1").arg(message));
}

void EyeTrackingSession::reportValidation() {
  pass_ = Pass::None;
  resultKnown_ = true;
  const CalibrationSequence::Result r = calibration_.result();
  drill_->noteEvent(sim::SimEventKind::EyeCalibrationResult, r.meanErrorDeg);
  emit logged(r.targetsMeasured
                  ? tr("Eye-tracker validation: %1 deg mean error (worst target %2 deg, %3 of %4 targets measured)")
                        .arg(r.meanErrorDeg, 0, 'f', 2).arg(r.maxErrorDeg, 0, 'f', 2)
                        .arg(r.targetsMeasured).arg(calibration_.targetCount())
                  : tr("Eye-tracker validation: no confident gaze on any target; check the tracker and calibrate again."));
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
  // A calibration started now makes `s` (read before it) stale for the calibration's state.
  const bool startingNow = calibrationWanted_;
  if (calibrationWanted_) calibrate();
  if (!startingNow) followTrackerCalibration(s.calibration);

  batch_.clear();
  tracker_->takeSamples(batch_);
  if (sim::GazeQueue* recorder = drill_->gazeInput()) recorder->push(batch_);
  for (const sim::GazeSample& g : batch_.gaze) calibration_.addGaze(g);
  for (const sim::PupilSample& p : batch_.pupil) calibration_.addPupil(p);

  const double t = now();
  if (calibration_.advance(t)) {
    if (pass_ == Pass::Calibration) {
      // Every target whose time is over, also those a slow frame skipped past.
      const bool done = calibration_.phase() == CalibrationSequence::Phase::Done;
      const int over = done ? calibration_.targetCount()
                            : calibration_.phase() == CalibrationSequence::Phase::Target ? calibration_.targetIndex() : 0;
      while (referencesSentFor_ < over) sendReferences(referencesSentFor_++);
      if (done) finishCalibrationPass(t);
    } else if (pass_ == Pass::Validation && calibration_.phase() == CalibrationSequence::Phase::Done) {
      reportValidation();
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
  const bool calibrationPass = pass_ == Pass::Calibration;
  switch (calibration_.phase()) {
    case CalibrationSequence::Phase::Countdown:
      return calibrationPass || !trackerCalibrated_
                 ? tr("Eye calibration in %1 s: look at the green targets").arg(int(std::ceil(calibration_.secondsLeft(t))))
                 : tr("Checking the calibration in %1 s: look at the targets again").arg(int(std::ceil(calibration_.secondsLeft(t))));
    case CalibrationSequence::Phase::Target:
      return tr("%1: look at the target (%2 of %3)")
          .arg(calibrationPass ? tr("Calibrating") : tr("Checking"))
          .arg(calibration_.targetIndex() + 1)
          .arg(calibration_.targetCount());
    default: break;
  }
  if (!failure_.isEmpty() && t < failureUntil_) return tr("Eye calibration failed: %1").arg(failure_);
  const eyetracking::TrackerStatus s = tracker_->status();
  if (s.state == eyetracking::TrackerState::Connected) return {};
  return tr("Eye tracker %1: %2").arg(eyetracking::trackerStateName(s.state), QString::fromStdString(s.message));
}

}  // namespace fivrs::session
