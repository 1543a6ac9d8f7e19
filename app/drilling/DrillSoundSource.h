#pragma once
// The drill sound as an endless PCM stream (QIODevice, pull mode): sim::DrillSoundSynth fed from
// controls that any thread may set (DrillSoundControls: atomics read once per block, no locks in
// the audio path). DrillSoundPlayer hands it to a QAudioSink on its audio thread; read directly
// it gives the same samples without any audio device (tests, offline rendering).
#include <QIODevice>

#include <atomic>
#include <memory>

#include "sim/DrillSoundSynth.h"

namespace fivrs {

// Written by any thread, read by the audio side once per block.
struct DrillSoundControls {
  std::atomic<bool> running{false};
  std::atomic<bool> muted{false};
  std::atomic<double> forceN{0.0};
  std::atomic<double> maxForceN{0.0};      // 0: keep the params' F_max
  std::atomic<unsigned> cueRequests{0};    // a counter, so no request is lost between blocks
  std::atomic<qint64> framesRendered{0};   // written by the audio side only
};
// A lock would let the GUI or the haptic thread stall the audio callback.
static_assert(std::atomic<double>::is_always_lock_free && std::atomic<unsigned>::is_always_lock_free);

class DrillSoundSource : public QIODevice {
 public:
  // Signed 16-bit PCM, `channels` interleaved (the mono signal on each), at params.sampleRate.
  DrillSoundSource(std::shared_ptr<DrillSoundControls> controls, const sim::DrillSoundParams& params, int channels,
                   QObject* parent = nullptr);

  bool isSequential() const override { return true; }
  // Always more to come: some backends only read what is announced here.
  qint64 bytesAvailable() const override { return (1 << 16) + QIODevice::bytesAvailable(); }
  int channels() const { return channels_; }
  const sim::DrillSoundParams& params() const { return synth_.params(); }

 protected:
  qint64 readData(char* data, qint64 maxlen) override;
  qint64 writeData(const char*, qint64) override { return -1; }

 private:
  void pullControls();

  std::shared_ptr<DrillSoundControls> controls_;
  sim::DrillSoundSynth synth_;
  int channels_;
  unsigned cuesSeen_ = 0;
};

}  // namespace fivrs
