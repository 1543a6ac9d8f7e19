#include "DrillSoundSource.h"

#include <algorithm>
#include <cstring>
#include <iterator>

namespace fivrs {

DrillSoundSource::DrillSoundSource(std::shared_ptr<DrillSoundControls> controls, const sim::DrillSoundParams& params,
                                   int channels, QObject* parent)
    : QIODevice(parent), controls_(std::move(controls)), synth_(params), channels_(std::max(1, channels)) {}

qint64 DrillSoundSource::readData(char* data, qint64 maxlen) {
  pullControls();
  const qint64 frameBytes = qint64(sizeof(int16_t)) * channels_;
  qint64 framesLeft = maxlen / frameBytes;
  const qint64 total = framesLeft * frameBytes;
  // A fixed stack buffer: `data` need not be aligned for int16_t, and no allocation here.
  int16_t chunk[1024];
  const qint64 chunkFrames = qint64(std::size(chunk)) / channels_;
  while (framesLeft > 0) {
    const int n = int(std::min(framesLeft, chunkFrames));
    synth_.render(chunk, n, channels_);
    std::memcpy(data, chunk, size_t(n) * size_t(frameBytes));
    data += n * frameBytes;
    framesLeft -= n;
  }
  controls_->framesRendered.fetch_add(total / frameBytes, std::memory_order_relaxed);
  return total;
}

void DrillSoundSource::pullControls() {
  synth_.setRunning(controls_->running.load(std::memory_order_relaxed));
  synth_.setMuted(controls_->muted.load(std::memory_order_relaxed));
  synth_.setCuttingForce(controls_->forceN.load(std::memory_order_relaxed));
  synth_.setMaxForce(controls_->maxForceN.load(std::memory_order_relaxed));
  const unsigned cues = controls_->cueRequests.load(std::memory_order_relaxed);
  if (cues != cuesSeen_) {
    cuesSeen_ = cues;
    synth_.playWarningCue();
  }
}

}  // namespace fivrs
