#pragma once
// A live drilling session in the workstation and in fivrs-session: the engine (engine/DrillEngine:
// simulation, haptic thread, recorder) over the active data set, the devices feeding it, and what
// comes back drained at display rate: carved voxels into the displayed occupancy through the
// Document (the views upload only the touched box), the drill pose, force, removed volume,
// warnings and the drill sound. The Qt side of a session; the rules live in the engine.
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "core/CameraFrame.h"
#include "core/Dataset.h"
#include "io/recording/CameraCompression.h"
#include "io/recording/RecordingCamera.h"
#include "sim/streams/DrillInput.h"
#include "sim/DrillParameters.h"
#include "sim/streams/LatestValue.h"
#include "sim/streams/SimulationOutput.h"

namespace fivrs {

class Document;
class DrillSoundPlayer;
namespace devices {
class HapticDevice;
class InputMixer;
}
namespace engine { class DrillEngine; }
namespace recording { class SessionRecorder; }
namespace sim {
class GazeQueue;
class SimulationChannel;
}

class DrillSession : public QObject {
  Q_OBJECT
 public:
  explicit DrillSession(Document* document, QObject* parent = nullptr);
  ~DrillSession() override;

  // Starts drilling the active data set in real time. False with a user-readable *error when it
  // has nothing to drill (no segmentation). The drill starts off.
  bool start(QString* error);
  void stop();
  // Says why a data set must not be drilled ("" when it may), asked by start(): a replay's data
  // set carries the replay's occupancy, which drilling would take over.
  using DrillRefusal = std::function<QString(const Dataset&)>;
  void setDrillRefusal(DrillRefusal refusal) { refusal_ = std::move(refusal); }
  bool active() const;
  std::shared_ptr<Dataset> dataset() const { return dataset_; }

  // The devices' mixer writes the input the haptic thread reads (owned by the session).
  devices::InputMixer* mixer() const { return mixer_; }
  // The drill sound follows this session (running, force, warnings; F_max = maxForceN).
  void setSound(DrillSoundPlayer* sound);
  // The haptic device that renders the force (null: none). The haptic thread sends it every
  // tick's force; its limits cap the simulation's force and stiffness.
  void setHapticDevice(devices::HapticDevice* device);

  // Record the next sessions to `folder` (HDF5, INTERFACES.md), under a pseudonym. Takes effect
  // at start(); an empty folder turns recording off.
  void setRecording(const QString& folder, const QString& participant);
  QString recordingFolder() const { return recordFolder_; }
  // Give the next recordings /gaze_data (an eye tracker is used); takes effect at start().
  void setRecordGaze(bool on) { recordGaze_ = on; }
  // Give the next recordings /vision_data with frames of this size (0: no cameras).
  void setRecordCameras(int width, int height,
                        recording::CameraCompression compression = recording::kDefaultCameraCompression) {
    cameraWidth_ = width, cameraHeight_ = height, cameraCompression_ = compression;
  }
  // The camera the next recordings' /metadata_v3 describes (view angle, stereo base); takes
  // effect at start().
  void setRecordingCamera(const recording::RecordingCameraModel& camera) { cameraModel_ = camera; }
  // Hands a camera frame to the recording (dropped, and counted by it, when not recording).
  void recordCameraFrame(CameraFrame frame);
  // The view (head) camera's pose at a displayed frame, session clock: the recording's camera_pose.
  void recordCameraPose(double time, const sim::Pose& pose);
  // Where eye-tracker samples go to be recorded; null when not recording or without gaze.
  sim::GazeQueue* gazeInput() const;
  // Seconds since this session's simulation started: its clock (the recording's), readable
  // from any thread; -1 before the first start.
  std::function<double()> sessionClock() const;
  bool recording() const { return recorder() != nullptr; }
  // Ends the running session's recording (files closed cleanly) while drilling goes on. A new
  // recording starts with the next start(): a recording always begins on the intact anatomy, so
  // replaying it stays exact.
  void stopRecording();
  // Bytes in the recording's files so far (0 when not recording).
  qint64 recordingBytes() const;
  // Files the running (or last) session wrote.
  QStringList recordedFiles() const;

  // Commands, queued to the haptic thread.
  void setBurr(const sim::Burr& burr);
  void setParameters(const sim::DrillParameters& parameters);
  const sim::DrillParameters& parameters() const { return params_; }
  void undoStroke();
  // Records a session event (eye-tracker calibration...) on the simulation clock.
  void noteEvent(sim::SimEventKind kind, double value = 0.0);
  void resetAnatomy();
  // Saline at the burr (the I key does the same through the devices): cools it.
  void setIrrigation(bool on);
  bool irrigation() const;

  // The anatomy as drilled so far: the segmentation with every removed voxel cleared (from the
  // displayed occupancy, so it is safe while the loop runs).
  std::shared_ptr<Dataset> drilledDataset() const;

  // The newest state drained from the haptic thread, and the loop's health.
  const sim::DrillState& state() const { return state_; }
  double worstTickMicros() const;
  double tickRateHz() const { return measuredRateHz_; }
  QString warningText() const { return warningText_; }
  // While a session runs: false when no segment is critical (a plain CT drilled from its
  // densities, or a segmentation without nerves and vessels): no warning can sound.
  bool knowsCriticalStructures() const;
  // A line for the dock and the HUD saying so, "" when critical structures are known.
  QString noCriticalNotice() const;
  QString segmentName(int index) const;
  // The name of critical structure t of DrillState's per-structure arrays (distances, temperatures).
  QString criticalStructureName(int t) const;

  // Drains now (the timer does it every frame); tests call it.
  void drain();

 signals:
  void activeChanged(bool active);
  void stateUpdated();
  void warningChanged(const QString& text);
  void irrigationChanged(bool on);
  void eventLogged(const QString& text);
  // The recording failed (disk full, folder not writable): drilling goes on without it.
  void recordingError(const QString& message);

 private:
  void handleEvent(const sim::SimEvent& e);
  void updateWarningText();  // near and hot critical structures
  void placeGoalAboveAnatomy();

  Document* document_;
  std::shared_ptr<Dataset> dataset_;
  DrillRefusal refusal_;
  std::unique_ptr<engine::DrillEngine> engine_;  // the running or last session's
  std::shared_ptr<sim::SimulationChannel> channel_;
  recording::SessionRecorder* recorder() const;
  QString recordFolder_, participant_ = QStringLiteral("anonymous");
  QStringList lastFiles_;
  bool startRecorder();
  bool recordGaze_ = false;
  int cameraWidth_ = 0, cameraHeight_ = 0;
  recording::CameraCompression cameraCompression_ = recording::kDefaultCameraCompression;
  recording::RecordingCameraModel cameraModel_;
  std::shared_ptr<std::atomic<int64_t>> clockOrigin_ = std::make_shared<std::atomic<int64_t>>(-1);
  void closeRecorder();
  sim::LatestValue<sim::DrillInput> input_;
  devices::InputMixer* mixer_ = nullptr;
  DrillSoundPlayer* sound_ = nullptr;
  std::atomic<devices::HapticDevice*> haptic_{nullptr};
  sim::DrillParameters params_;
  sim::DrillState state_;
  QTimer drainTimer_;
  std::vector<sim::OccupancyChange> changes_;
  std::vector<double> warningDistance_;  // per segment, +inf when not warned
  std::vector<uint8_t> heatWarned_;      // per segment, 1 while in its heat warning
  QString warningText_;
  uint64_t lastTicks_ = 0;
  qint64 lastDrainMs_ = 0;
  double measuredRateHz_ = 0.0;
};

}  // namespace fivrs
