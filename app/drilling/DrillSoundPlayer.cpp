#include "DrillSoundPlayer.h"

#include <QAudioDevice>
#include <QAudioFormat>
#include <QAudioSink>
#include <QIODevice>
#include <QMediaDevices>
#include <algorithm>

#include "DrillSoundSource.h"

namespace fivrs {

namespace detail {

namespace {

QString errorText(QAudio::Error error) {
  switch (error) {
    case QAudio::NoError: return {};
    case QAudio::OpenError: return QStringLiteral("the audio output could not be opened");
    case QAudio::IOError: return QStringLiteral("the audio output failed (I/O error)");
    case QAudio::UnderrunError: return QStringLiteral("the audio output ran dry");
    case QAudio::FatalError: return QStringLiteral("the audio output failed (fatal error)");
  }
  return QStringLiteral("the audio output failed");
}

// 16-bit PCM (what the synth renders) at the device's own rate if it takes it, else a common
// rate; mono or stereo, the synth's mono signal goes to every channel.
QAudioFormat chooseFormat(const QAudioDevice& device) {
  const QAudioFormat preferred = device.preferredFormat();
  const int rates[] = {preferred.sampleRate(), 48000, 44100};
  const int channelCounts[] = {std::clamp(preferred.channelCount(), 1, 2), 2, 1};
  for (int rate : rates)
    for (int channels : channelCounts) {
      if (rate <= 0) continue;
      QAudioFormat format;
      format.setSampleRate(rate);
      format.setChannelCount(channels);
      format.setSampleFormat(QAudioFormat::Int16);
      if (device.isFormatSupported(format)) return format;
    }
  return {};
}

}  // namespace

// Owns the sink and the source on the audio thread; created and destroyed there.
class DrillSoundWorker : public QObject {
  Q_OBJECT
 public:
  DrillSoundWorker(const QAudioDevice& device, const QAudioFormat& format, const sim::DrillSoundParams& params,
                   std::shared_ptr<DrillSoundControls> controls)
      : device_(device), format_(format), params_(params), controls_(std::move(controls)) {}
  // The sink first: closing it disconnects from the source, which must still exist then.
  ~DrillSoundWorker() override { delete sink_; }

  void start() {
    params_.sampleRate = format_.sampleRate();
    source_ = new DrillSoundSource(controls_, params_, format_.channelCount(), this);
    source_->open(QIODevice::ReadOnly);
    sink_ = new QAudioSink(device_, format_, this);
    // ~60 ms: the pitch follows the force promptly, with room for a scheduling hiccup.
    sink_->setBufferSize(format_.bytesForDuration(60000));
    connect(sink_, &QAudioSink::stateChanged, this, [this](QAudio::State) { check(); });
    sink_->start(source_);
    check();
  }

 signals:
  void failed(const QString& reason);

 private:
  void check() {
    const QAudio::Error error = sink_->error();
    // An underrun is a glitch, not a failure: the source is endless, it only came late.
    if (error == QAudio::NoError || error == QAudio::UnderrunError || failed_) return;
    failed_ = true;
    emit failed(errorText(error));
    sink_->stop();
  }

  QAudioDevice device_;
  QAudioFormat format_;
  sim::DrillSoundParams params_;
  std::shared_ptr<DrillSoundControls> controls_;
  DrillSoundSource* source_ = nullptr;
  QAudioSink* sink_ = nullptr;
  bool failed_ = false;
};

}  // namespace detail

DrillSoundPlayer::DrillSoundPlayer(const sim::DrillSoundParams& params, QObject* parent)
    : QObject(parent), controls_(std::make_shared<DrillSoundControls>()) {
  thread_.setObjectName(QStringLiteral("fivrs-audio"));
  const QAudioDevice device = QMediaDevices::defaultAudioOutput();
  if (device.isNull()) {
    reason_ = QStringLiteral("no audio output device");
    return;
  }
  const QAudioFormat format = detail::chooseFormat(device);
  if (!format.isValid()) {
    reason_ = QStringLiteral("the audio output '%1' takes no 16-bit PCM format").arg(device.description());
    return;
  }
  available_ = true;
  deviceName_ = device.description();

  auto* worker = new detail::DrillSoundWorker(device, format, params, controls_);
  worker->moveToThread(&thread_);
  // Deleted on the audio thread as it ends, which stops and closes the sink there.
  connect(&thread_, &QThread::finished, worker, &QObject::deleteLater);
  connect(worker, &detail::DrillSoundWorker::failed, this, &DrillSoundPlayer::fail);
  thread_.start();
  QMetaObject::invokeMethod(worker, &detail::DrillSoundWorker::start, Qt::QueuedConnection);
}

DrillSoundPlayer::~DrillSoundPlayer() {
  thread_.quit();
  thread_.wait();
}

void DrillSoundPlayer::setRunning(bool running) { controls_->running.store(running, std::memory_order_relaxed); }
bool DrillSoundPlayer::running() const { return controls_->running.load(std::memory_order_relaxed); }

void DrillSoundPlayer::setCuttingForce(double newtons) {
  controls_->forceN.store(newtons, std::memory_order_relaxed);
}
double DrillSoundPlayer::cuttingForce() const { return controls_->forceN.load(std::memory_order_relaxed); }

void DrillSoundPlayer::setMaxForce(double newtons) {
  if (newtons > 0) controls_->maxForceN.store(newtons, std::memory_order_relaxed);
}

double DrillSoundPlayer::maxForce() const { return controls_->maxForceN.load(std::memory_order_relaxed); }

void DrillSoundPlayer::setMuted(bool muted) { controls_->muted.store(muted, std::memory_order_relaxed); }
bool DrillSoundPlayer::muted() const { return controls_->muted.load(std::memory_order_relaxed); }

void DrillSoundPlayer::playWarningCue() { controls_->cueRequests.fetch_add(1, std::memory_order_relaxed); }

qint64 DrillSoundPlayer::framesRendered() const {
  return controls_->framesRendered.load(std::memory_order_relaxed);
}

void DrillSoundPlayer::fail(const QString& reason) {
  if (!available_) return;
  available_ = false;
  reason_ = reason;
  emit availabilityChanged(false, reason_);
}

}  // namespace fivrs

#include "DrillSoundPlayer.moc"
