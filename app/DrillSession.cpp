#include "DrillSession.h"

#include <QDateTime>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QThread>
#include <chrono>
#include <cmath>
#include <limits>

#include "DrillSoundPlayer.h"
#include "model/Document.h"
#include "devices/HapticDevice.h"
#include "io/recording/RecordingMetadata.h"
#include "io/replay/ReplayCarving.h"
#include "io/recording/SessionRecorder.h"
#include "devices/InputMixer.h"
#include "sim/DrillSimulation.h"
#include "sim/OccupancyMirror.h"
#include "sim/streams/SimulationChannel.h"
#include "sim/SimulationThread.h"

namespace fivrs {

DrillSession::DrillSession(Document* document, QObject* parent)
    : QObject(parent), document_(document), mixer_(new devices::InputMixer(&input_, this)) {
  drainTimer_.setInterval(16);  // display rate
  connect(&drainTimer_, &QTimer::timeout, this, &DrillSession::drain);
  connect(mixer_, &devices::InputMixer::burrChangeRequested, this, &DrillSession::setBurr);
  connect(mixer_, &devices::InputMixer::commandDeviceLost, this, &DrillSession::eventLogged);
  // Another data set shown: this session's anatomy is no longer what the views draw.
  connect(document_, &Document::activeDatasetChanged, this, [this] {
    if (active() && document_->activeDataset() != dataset_) stop();
  });
}

DrillSession::~DrillSession() { stop(); }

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
  try {
    sim_ = std::make_unique<sim::DrillSimulation>(*dataset, params_);
  } catch (const std::invalid_argument& e) {
    if (error) *error = tr("'%1' cannot be drilled: %2").arg(QString::fromStdString(dataset->name), e.what());
    return false;
  } catch (const std::bad_alloc&) {
    if (error) *error = tr("Not enough memory to drill '%1'.").arg(QString::fromStdString(dataset->name));
    return false;
  }
  dataset_ = dataset;
  // The views carve from the displayed occupancy; it starts as the simulation's.
  dataset_->occupancy = sim_->occupancyVolume();
  document_->notifyVoxelsChanged(dataset_->geometry().wholeBox());

  sim::ChannelOptions options;
  channel_ = std::make_shared<sim::SimulationChannel>(options);
  sim_->subscribe(channel_);
  startRecorder();
  warningDistance_.assign(sim_->material().segments().size(), std::numeric_limits<double>::infinity());
  warningText_.clear();

  placeGoalAboveAnatomy();
  mixer_->setBurr(sim_->state().burrSpec);
  mixer_->start();
  thread_ = std::make_unique<sim::SimulationThread>(*sim_);
  // The loop ticks on a steady clock from here: the session clock for eye-tracker samples.
  clockOrigin_->store(std::chrono::steady_clock::now().time_since_epoch().count());
  thread_->start(
      [this, staleTicks = uint64_t(0.25 * params_.rateHz), lastFresh = uint64_t(0)](
          uint64_t tick, double, sim::DrillInput& in, sim::Burr&) mutable {
        bool fresh = false;
        in = input_.read(&fresh);
        // The mixer publishes every few ms; silence for a quarter second means the GUI thread
        // (and with it the devices) stalled: stop the drill rather than keep the last command.
        if (fresh) lastFresh = tick;
        else if (tick - lastFresh > staleTicks) in.drillOn = false;
        if (devices::HapticDevice* h = haptic_.load(std::memory_order_acquire)) h->setForce(sim_->state().force);
        return true;
      },
      sim::Pacing::RealTime);
  lastTicks_ = 0;
  lastDrainMs_ = QDateTime::currentMSecsSinceEpoch();
  drainTimer_.start();
  emit activeChanged(true);
  emit eventLogged(tr("Drilling session started on %1 (drill off; Space or the pedal turns it on).")
                       .arg(QString::fromStdString(dataset_->name)));
  return true;
}

void DrillSession::stop() {
  if (!thread_) return;
  thread_->stop();
  drainTimer_.stop();
  mixer_->stop();
  drain();
  thread_.reset();
  closeRecorder();
  if (sound_) sound_->setRunning(false);
  warningText_.clear();
  emit warningChanged(QString());
  emit activeChanged(false);
  emit eventLogged(tr("Drilling session stopped."));
}

void DrillSession::recordCameraFrame(CameraFrame frame) {
  if (recorder_ && cameraWidth_ > 0) recorder_->cameraInput().push(std::move(frame));
}

void DrillSession::recordCameraPose(double time, const sim::Pose& pose) {
  if (recorder_) recorder_->cameraInput().pushPose(time, pose);
}

sim::GazeQueue* DrillSession::gazeInput() const {
  return recorder_ && recordGaze_ ? &recorder_->gazeInput() : nullptr;
}

std::function<double()> DrillSession::sessionClock() const {
  return [origin = clockOrigin_] {
    const int64_t o = origin->load();
    if (o < 0) return -1.0;
    const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    return double(now - o) * double(std::chrono::steady_clock::period::num) / double(std::chrono::steady_clock::period::den);
  };
}

void DrillSession::stopRecording() {
  if (!recorder_) return;
  if (thread_) {
    sim::SimulationCommand c;
    c.kind = sim::SimulationCommand::Kind::Unsubscribe;
    c.channel = recordChannel_;
    // The loop applies commands between ticks: detached within a few milliseconds.
    while (!thread_->post(c)) QThread::msleep(1);
    QElapsedTimer wait;
    wait.start();
    while (recordChannel_->subscribed() && wait.elapsed() < 2000) QThread::msleep(1);
  }
  closeRecorder();
}

void DrillSession::closeRecorder() {
  if (!recorder_) return;
  recorder_->stop();
  lastFiles_.clear();
  for (const std::string& f : recorder_->files()) lastFiles_ << QString::fromStdString(f);
  emit eventLogged(tr("Recorded %1 file(s) in %2").arg(lastFiles_.size()).arg(recordFolder_));
  recorder_.reset();
  recordChannel_.reset();
}

qint64 DrillSession::recordingBytes() const {
  if (!recorder_) return 0;
  qint64 bytes = 0;
  for (const std::string& f : recorder_->files()) bytes += QFileInfo(QString::fromStdString(f)).size();
  return bytes;
}

void DrillSession::setRecording(const QString& folder, const QString& participant) {
  recordFolder_ = folder;
  participant_ = participant.trimmed().isEmpty() ? QStringLiteral("anonymous") : participant.trimmed();
}

QStringList DrillSession::recordedFiles() const {
  if (!recorder_) return lastFiles_;
  QStringList files;
  for (const std::string& f : recorder_->files()) files << QString::fromStdString(f);
  return files;
}

bool DrillSession::startRecorder() {
  lastFiles_.clear();
  if (recordFolder_.isEmpty()) return false;
  sim::ChannelOptions options;
  options.occupancy = false;  // the recorder keeps removals, not fractional occupancy
  recordChannel_ = std::make_shared<sim::SimulationChannel>(options);
  sim_->subscribe(recordChannel_);
  recording::RecorderOptions ro;
  ro.folder = recordFolder_.toStdString();
  ro.initialBurr = sim_->state().burrSpec;
  ro.gaze = recordGaze_;
  ro.cameraWidth = cameraWidth_;
  ro.cameraHeight = cameraHeight_;
  ro.cameraCompression = cameraCompression_;
  // Called on the recorder thread: hand the message to the GUI thread.
  ro.onError = [this](const std::string& e) {
    const QString message = tr("Recording stopped: %1 (drilling goes on)").arg(QString::fromStdString(e));
    QMetaObject::invokeMethod(this, [this, message] {
      emit recordingError(message);
      emit eventLogged(message);
    }, Qt::QueuedConnection);
  };
  recorder_ = std::make_unique<recording::SessionRecorder>(
      ro, recording::RecordingMetadata::fromDataset(*dataset_, recording::anatomySha256(*dataset_), participant_.toStdString()),
      *recordChannel_);
  const bool ok = recorder_->start();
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
  if (!thread_) return;
  sim::SimulationCommand c;
  c.kind = sim::SimulationCommand::Kind::SetBurr;
  c.burr = burr;
  thread_->post(c);
}

void DrillSession::setParameters(const sim::DrillParameters& parameters) {
  params_ = parameters;
  if (!thread_) return;
  sim::SimulationCommand c;
  c.kind = sim::SimulationCommand::Kind::SetParameters;
  c.parameters = parameters;
  thread_->post(c);
}

void DrillSession::undoStroke() {
  if (!thread_) return;
  sim::SimulationCommand c;
  c.kind = sim::SimulationCommand::Kind::UndoStroke;
  thread_->post(c);
}

void DrillSession::noteEvent(sim::SimEventKind kind, double value) {
  if (!thread_) return;
  sim::SimulationCommand c;
  c.kind = sim::SimulationCommand::Kind::Note;
  c.event.kind = kind;
  c.event.value = value;
  thread_->post(c);
}

void DrillSession::resetAnatomy() {
  if (!thread_) return;
  sim::SimulationCommand c;
  c.kind = sim::SimulationCommand::Kind::Reset;
  thread_->post(c);
}

double DrillSession::worstTickMicros() const { return thread_ ? thread_->worstTickMicros() : 0.0; }

QString DrillSession::segmentName(int index) const {
  if (!sim_ || index < 0 || index >= int(sim_->material().segments().size())) return tr("material");
  return QString::fromStdString(sim_->material().segments()[std::size_t(index)].name);
}

void DrillSession::drain() {
  if (!sim_ || !channel_) return;
  // Carved voxels: into the displayed occupancy, one box per drain.
  VoxelBox dirty;
  changes_.resize(1 << 16);
  for (;;) {
    const std::size_t n = channel_->occupancy()->popMany(changes_.data(), changes_.size());
    if (!n) break;
    if (dataset_ && dataset_->occupancy) dirty.merge(sim::applyOccupancyChanges(*dataset_->occupancy, changes_.data(), n));
  }
  if (document_->activeDataset() == dataset_) document_->notifyVoxelsChanged(dirty);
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
  if (thread_ && now - lastDrainMs_ >= 500) {
    const uint64_t ticks = thread_->ticks();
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
      QStringList near;
      for (std::size_t s = 0; s < warningDistance_.size(); ++s)
        if (std::isfinite(warningDistance_[s])) near << segmentName(int(s));
      const QString text = near.isEmpty() ? QString() : tr("Near %1").arg(near.join(", "));
      if (text != warningText_) {
        warningText_ = text;
        emit warningChanged(text);
      }
      if (e.kind == K::WarningEnter)
        emit eventLogged(at + tr("within %1 mm of %2").arg(e.value, 0, 'f', 1).arg(segmentName(e.segmentIndex)));
      break;
    }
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

std::shared_ptr<Dataset> DrillSession::drilledDataset() const {
  if (!dataset_ || !dataset_->segmentation || !dataset_->occupancy) return nullptr;
  // Removed: material the session started with that has less than half of it left, the same
  // rule as the simulation's own result; the replay's code applies it to the anatomy.
  const uint8_t* occ = dataset_->occupancy->data<uint8_t>();
  const std::vector<uint8_t>& initial = sim_->material().initialOccupancy();
  std::vector<uint8_t> removed(initial.size(), 0);
  for (std::size_t v = 0; v < removed.size(); ++v) removed[v] = initial[v] && occ[v] < sim::MaterialGrid::kSolidThreshold;
  auto out = recording::drilledAnatomy(*dataset_, removed);
  out->occupancy.reset();
  return out;
}

}  // namespace fivrs
