#include "DrillSession.h"

#include <QDateTime>
#include <QFileInfo>
#include <chrono>
#include <cmath>
#include <limits>

#include "DrillSoundPlayer.h"
#include "model/Document.h"
#include "devices/HapticDevice.h"
#include "devices/InputMixer.h"
#include "engine/DrillEngine.h"
#include "io/recording/SessionRecorder.h"
#include "sim/DrillSimulation.h"
#include "sim/OccupancyMirror.h"

namespace fivrs {

DrillSession::DrillSession(Document* document, QObject* parent)
    : QObject(parent), document_(document), mixer_(new devices::InputMixer(&input_, this)) {
  drainTimer_.setInterval(16);  // display rate
  connect(&drainTimer_, &QTimer::timeout, this, &DrillSession::drain);
  connect(mixer_, &devices::InputMixer::burrChangeRequested, this, &DrillSession::setBurr);
  connect(mixer_, &devices::InputMixer::commandDeviceLost, this, &DrillSession::eventLogged);
  connect(mixer_, &devices::InputMixer::irrigationChanged, this, &DrillSession::irrigationChanged);
  // Another data set shown: this session's anatomy is no longer what the views draw.
  connect(document_, &Document::activeDatasetChanged, this, [this] {
    if (active() && document_->activeDataset() != dataset_) stop();
  });
}

DrillSession::~DrillSession() { stop(); }

bool DrillSession::active() const { return engine_ && engine_->running(); }

bool DrillSession::start(QString* error) {
  stop();
  std::shared_ptr<Dataset> dataset = document_->activeDataset();
  if (!dataset) {
    if (error) *error = tr("Open a data set with a segmentation first (File > Open, or the demo anatomy).");
    return false;
  }
  if (const QString why = refusal_ ? refusal_(*dataset) : QString(); !why.isEmpty()) {
    if (error) *error = why;
    return false;
  }
  std::string why;
  engine_ = engine::DrillEngine::create(dataset, params_, &why);
  if (!engine_) {
    if (error) *error = QString::fromStdString(why);
    return false;
  }
  dataset_ = dataset;
  // The views carve from the displayed occupancy; it starts as the simulation's.
  document_->setOccupancy(dataset_, engine_->simulation().occupancyVolume());
  channel_ = engine_->addChannel();
  startRecorder();
  warningDistance_.assign(engine_->simulation().material().segments().size(), std::numeric_limits<double>::infinity());
  heatWarned_.assign(warningDistance_.size(), 0);
  warningText_.clear();

  placeGoalAboveAnatomy();
  mixer_->setBurr(engine_->simulation().state().burrSpec);
  mixer_->start();
  // The loop ticks on a steady clock from here: the session clock for eye-tracker samples.
  clockOrigin_->store(std::chrono::steady_clock::now().time_since_epoch().count());
  engine::RealTimeIo io;
  io.input = &input_;
  io.force = [this](const Vec3& force) {
    if (devices::HapticDevice* h = haptic_.load(std::memory_order_acquire)) h->setForce(force);
  };
  engine_->start(std::move(io));
  lastTicks_ = 0;
  lastDrainMs_ = QDateTime::currentMSecsSinceEpoch();
  drainTimer_.start();
  emit activeChanged(true);
  emit eventLogged(tr("Drilling session started on %1 (drill off; Space or the pedal turns it on).")
                       .arg(QString::fromStdString(dataset_->name)));
  if (!knowsCriticalStructures()) emit eventLogged(noCriticalNotice());
  if (!engine_->simulation().material().densityScale().empty())
    emit eventLogged(params_.hardnessFromCt
                         ? tr("Bone hardness follows the CT's density: cortex is harder than trabecular bone, air cells give way.")
                         : tr("Bone hardness is per segment: the CT's density is not used (Drill dock)."));
  return true;
}

void DrillSession::stop() {
  if (!active()) return;
  engine_->stop();
  drainTimer_.stop();
  mixer_->stop();
  drain();
  closeRecorder();
  if (sound_) sound_->setRunning(false);
  warningText_.clear();
  emit warningChanged(QString());
  emit activeChanged(false);
  emit eventLogged(tr("Drilling session stopped."));
}

void DrillSession::recordCameraFrame(CameraFrame frame) {
  if (recorder() && cameraWidth_ > 0) recorder()->cameraInput().push(std::move(frame));
}

void DrillSession::recordCameraPose(double time, const sim::Pose& pose) {
  if (recorder()) recorder()->cameraInput().pushPose(time, pose);
}

recording::SessionRecorder* DrillSession::recorder() const { return engine_ ? engine_->recorder() : nullptr; }

sim::GazeQueue* DrillSession::gazeInput() const {
  return recorder() && recordGaze_ ? &recorder()->gazeInput() : nullptr;
}

std::function<double()> DrillSession::sessionClock() const {
  return [origin = clockOrigin_] {
    const int64_t o = origin->load();
    if (o < 0) return -1.0;
    const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    return double(now - o) * double(std::chrono::steady_clock::period::num) / double(std::chrono::steady_clock::period::den);
  };
}

void DrillSession::stopRecording() { closeRecorder(); }

void DrillSession::closeRecorder() {
  if (!recorder()) return;
  engine_->stopRecording();
  lastFiles_.clear();
  for (const std::string& f : engine_->recordedFiles()) lastFiles_ << QString::fromStdString(f);
  emit eventLogged(tr("Recorded %1 file(s) in %2").arg(lastFiles_.size()).arg(recordFolder_));
}

qint64 DrillSession::recordingBytes() const {
  if (!recorder()) return 0;
  qint64 bytes = 0;
  for (const std::string& f : recorder()->files()) bytes += QFileInfo(QString::fromStdString(f)).size();
  return bytes;
}

void DrillSession::setRecording(const QString& folder, const QString& participant) {
  recordFolder_ = folder;
  participant_ = participant.trimmed().isEmpty() ? QStringLiteral("anonymous") : participant.trimmed();
}

QStringList DrillSession::recordedFiles() const {
  if (!recorder()) return lastFiles_;
  QStringList files;
  for (const std::string& f : recorder()->files()) files << QString::fromStdString(f);
  return files;
}

bool DrillSession::startRecorder() {
  lastFiles_.clear();
  if (recordFolder_.isEmpty()) return false;
  recording::RecorderOptions ro;
  ro.folder = recordFolder_.toStdString();
  ro.gaze = recordGaze_;
  ro.cameraWidth = cameraWidth_;
  ro.cameraHeight = cameraHeight_;
  ro.cameraCompression = cameraCompression_;
  ro.camera = cameraModel_;
  // Called on the recorder thread: hand the message to the GUI thread.
  ro.onError = [this](const std::string& e) {
    const QString message = tr("Recording stopped: %1 (drilling goes on)").arg(QString::fromStdString(e));
    QMetaObject::invokeMethod(this, [this, message] {
      emit recordingError(message);
      emit eventLogged(message);
    }, Qt::QueuedConnection);
  };
  const bool ok = engine_->startRecording(ro, participant_.toStdString());
  if (ok) emit eventLogged(tr("Recording to %1 as '%2'").arg(recordFolder_, participant_));
  return ok;
}

void DrillSession::placeGoalAboveAnatomy() {
  // Start above the middle of the anatomy's superior face, burr pointing down.
  const ImageGeometry& g = dataset_->geometry();
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (int c = 0; c < 8; ++c) {
    const Vec3 p = g.indexToPhysical({(c & 1) ? g.dims[0] - 1.0 : 0.0, (c & 2) ? g.dims[1] - 1.0 : 0.0,
                                      (c & 4) ? g.dims[2] - 1.0 : 0.0});
    for (int a = 0; a < 3; ++a) { lo[a] = std::min(lo[a], p[a]); hi[a] = std::max(hi[a], p[a]); }
  }
  const Vec3 tip{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), hi[2] + 5.0};
  mixer_->setGoalBounds({lo[0] - 20, lo[1] - 20, lo[2] - 20}, {hi[0] + 20, hi[1] + 20, hi[2] + 40});
  mixer_->setGoal(sim::Pose::fromTipAndAxis(tip, {0, 0, 1}));
}

void DrillSession::setHapticDevice(devices::HapticDevice* device) {
  haptic_.store(device, std::memory_order_release);
  if (!device) return;
  connect(device, &QObject::destroyed, this, [this, device] {
    devices::HapticDevice* expected = device;
    haptic_.compare_exchange_strong(expected, nullptr);
  });
  sim::DrillParameters p = params_;
  p.maxForceN = std::min(p.maxForceN, device->maxForceN());
  p.stiffnessNPerMm = std::min(p.stiffnessNPerMm, device->maxStiffnessNPerMm());
  setParameters(p);
}

void DrillSession::setBurr(const sim::Burr& burr) {
  mixer_->setBurr(burr);
  if (active()) engine_->setBurr(burr);
}

void DrillSession::setParameters(const sim::DrillParameters& parameters) {
  params_ = parameters;
  if (active()) engine_->setParameters(parameters);
  // FIVRS eq. 1's F_max: the most force this drill renders (the connected device's maximum).
  if (sound_) sound_->setMaxForce(params_.maxForceN);
}

void DrillSession::setSound(DrillSoundPlayer* sound) {
  sound_ = sound;
  if (sound_) sound_->setMaxForce(params_.maxForceN);
}

void DrillSession::undoStroke() {
  if (active()) engine_->undoStroke();
}

void DrillSession::noteEvent(sim::SimEventKind kind, double value) {
  if (active()) engine_->note(kind, value);
}

void DrillSession::resetAnatomy() {
  if (active()) engine_->reset();
}

double DrillSession::worstTickMicros() const { return active() ? engine_->worstTickMicros() : 0.0; }

bool DrillSession::knowsCriticalStructures() const { return !engine_ || engine_->knowsCriticalStructures(); }

QString DrillSession::noCriticalNotice() const {
  if (knowsCriticalStructures()) return {};
  return engine_->drilledFromCt()
             ? tr("No critical structures are known: this CT has no segmentation, so it is drilled from its densities "
                  "and no warning will sound near a nerve or vessel. Mark them with the segment editor or automatic "
                  "segmentation first.")
             : tr("No segment is marked critical: no warning will sound near a nerve or vessel. Mark them in the "
                  "Segments panel.");
}

QString DrillSession::segmentName(int index) const {
  if (!engine_ || index < 0 || index >= int(engine_->simulation().material().segments().size())) return tr("material");
  return QString::fromStdString(engine_->simulation().material().segments()[std::size_t(index)].name);
}

void DrillSession::drain() {
  if (!engine_ || !channel_) return;
  // Carved voxels: into the displayed occupancy, one box per drain.
  changes_.resize(1 << 16);
  document_->editOccupancy(dataset_, [this](Volume& occupancy) {
    VoxelBox dirty;
    while (const std::size_t n = channel_->occupancy()->popMany(changes_.data(), changes_.size()))
      dirty.merge(sim::applyOccupancyChanges(occupancy, changes_.data(), n));
    return dirty;
  });
  sim::VoxelRemoval removal;
  while (channel_->removals()->pop(removal)) {}
  sim::VoxelRestoration restoration;
  while (channel_->restorations()->pop(restoration)) {}
  sim::DrillState s;
  bool any = false;
  while (channel_->states()->pop(s)) any = true;
  if (any) state_ = s;
  sim::SimEvent e;
  while (channel_->events()->pop(e)) handleEvent(e);

  const qint64 now = QDateTime::currentMSecsSinceEpoch();
  if (active() && now - lastDrainMs_ >= 500) {
    const uint64_t ticks = engine_->ticks();
    measuredRateHz_ = double(ticks - lastTicks_) * 1000.0 / double(now - lastDrainMs_);
    lastTicks_ = ticks;
    lastDrainMs_ = now;
  }
  if (sound_) {
    sound_->setRunning(state_.drillOn && state_.speed > 0);
    sound_->setCuttingForce(state_.cuttingForceN);
  }
  emit stateUpdated();
}

void DrillSession::handleEvent(const sim::SimEvent& e) {
  using K = sim::SimEventKind;
  const QString at = QString::number(e.time, 'f', 2) + " s: ";
  switch (e.kind) {
    case K::WarningEnter:
    case K::WarningLeave: {
      if (e.segmentIndex < 0 || e.segmentIndex >= int(warningDistance_.size())) break;
      warningDistance_[std::size_t(e.segmentIndex)] =
          e.kind == K::WarningEnter ? e.value : std::numeric_limits<double>::infinity();
      if (e.kind == K::WarningEnter && sound_) sound_->playWarningCue();
      updateWarningText();
      if (e.kind == K::WarningEnter)
        emit eventLogged(at + tr("within %1 mm of %2").arg(e.value, 0, 'f', 1).arg(segmentName(e.segmentIndex)));
      break;
    }
    case K::HeatWarningEnter:
    case K::HeatWarningLeave:
      if (e.segmentIndex < 0 || e.segmentIndex >= int(heatWarned_.size())) break;
      heatWarned_[std::size_t(e.segmentIndex)] = e.kind == K::HeatWarningEnter;
      if (e.kind == K::HeatWarningEnter && sound_) sound_->playWarningCue();
      updateWarningText();
      emit eventLogged(at + (e.kind == K::HeatWarningEnter
                                 ? tr("%1 is hot (%2 °C): irrigate").arg(segmentName(e.segmentIndex)).arg(e.value, 0, 'f', 1)
                                 : tr("%1 cooled down").arg(segmentName(e.segmentIndex))));
      break;
    case K::IrrigationOn: emit eventLogged(at + tr("irrigation on")); break;
    case K::IrrigationOff: emit eventLogged(at + tr("irrigation off")); break;
    case K::CriticalViolation:
      if (sound_) sound_->playWarningCue();
      emit eventLogged(at + tr("%1 was drilled").arg(segmentName(e.segmentIndex)));
      break;
    case K::DeviceDisconnected: emit eventLogged(at + tr("drill stopped: its device disconnected")); break;
    case K::DrillOn: emit eventLogged(at + tr("drill on")); break;
    case K::DrillOff: emit eventLogged(at + tr("drill off")); break;
    case K::BurrChange: emit eventLogged(at + tr("burr: %1").arg(QString::fromStdString(sim::burrLabel(e.burr)))); break;
    case K::StrokeUndone: emit eventLogged(at + tr("stroke undone (%1 voxels restored)").arg(e.value)); break;
    case K::Reset: emit eventLogged(at + tr("anatomy reset (%1 voxels restored)").arg(e.value)); break;
    default: break;
  }
}

void DrillSession::updateWarningText() {
  QStringList near, hot;
  for (std::size_t s = 0; s < warningDistance_.size(); ++s) {
    if (std::isfinite(warningDistance_[s])) near << segmentName(int(s));
    if (s < heatWarned_.size() && heatWarned_[s]) hot << segmentName(int(s));
  }
  QStringList parts;
  if (!near.isEmpty()) parts << tr("Near %1").arg(near.join(", "));
  if (!hot.isEmpty()) parts << tr("Hot: %1 (irrigate)").arg(hot.join(", "));
  const QString text = parts.join(QStringLiteral("; "));
  if (text == warningText_) return;
  warningText_ = text;
  emit warningChanged(text);
}

QString DrillSession::criticalStructureName(int t) const {
  if (!engine_ || t < 0 || std::size_t(t) >= engine_->simulation().thermal().structureCount()) return tr("critical structure");
  return segmentName(engine_->simulation().thermal().structureSegment(std::size_t(t)));
}

void DrillSession::setIrrigation(bool on) { mixer_->setIrrigation(on); }
bool DrillSession::irrigation() const { return mixer_->irrigation(); }

std::shared_ptr<Dataset> DrillSession::drilledDataset() const {
  if (!engine_ || !dataset_ || !dataset_->occupancy) return nullptr;
  // From the displayed occupancy, so it is safe while the loop runs (the engine's one rule).
  auto out = engine_->drilledAnatomy(dataset_->occupancy->data<uint8_t>());
  out->occupancy.reset();
  return out;
}

}  // namespace fivrs
