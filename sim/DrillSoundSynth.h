#pragma once
// The sound of a high-speed otology drill, synthesized sample by sample: a motor whine whose
// pitch drops as the burr is loaded (FIVRS eq. 1, p = p_max - |F| / F_max), grinding noise
// while cutting, and a short two-tone warning cue mixed on top (critical structure contact).
//
// Plain C++ and deterministic: the same calls at the same frame positions give the same samples,
// however the output is split into blocks. Not thread-safe: one thread (the audio callback) owns
// an instance; other threads hand values over through atomics (app/DrillSoundPlayer).
#include <array>
#include <cstdint>

namespace fivrs::sim {

struct DrillSoundParams {
  int sampleRate = 48000;
  // 80 000 rpm / 60 = 1333 rev/s: the whine of an unloaded high-speed drill.
  double baseFrequencyHz = 80000.0 / 60.0;
  // Relative amplitudes of the fundamental and its overtones; normalised so their sum is 1.
  std::array<double, 4> harmonics{1.0, 0.35, 0.18, 0.08};
  // FIVRS eq. 1. fMaxN is the device's maximum force: a stall-like load gives the lowest pitch.
  double pMax = 1.0;
  double pMin = 0.6;
  double fMaxN = 4.0;
  double volume = 0.3;           // whine peak, full scale = 1
  double idleNoise = 0.01;       // air hiss of a free-running drill
  double chatterNoise = 0.08;    // grinding noise at full load (|F| >= fMaxN)
  double chatterTremolo = 0.25;  // amplitude roughness at full load, 0..1
  double chatterRateHz = 37.0;   // irregular enough not to sound like a tone
  double rampMs = 20.0;          // start/stop/mute fade: no clicks
  double pitchSmoothingMs = 25.0;  // one-pole time constant: force arrives in steps
  // Warning cue: high then low tone, short fades at both ends.
  double cueHighHz = 2000.0;
  double cueLowHz = 1500.0;
  double cueMs = 150.0;
  double cueFadeMs = 5.0;
  double cueVolume = 0.35;
  uint32_t noiseSeed = 0x9E3779B9u;
};

class DrillSoundSynth {
 public:
  explicit DrillSoundSynth(const DrillSoundParams& params = {});

  const DrillSoundParams& params() const { return params_; }

  void setRunning(bool running) { running_ = running; }
  bool running() const { return running_; }
  // Contact force on the burr, any sign (the magnitude counts). NaN counts as no contact.
  void setCuttingForce(double newtons);
  double cuttingForce() const { return forceN_; }
  // F_max of eq. 1: the connected device's maximum force (devices differ). Ignored unless > 0.
  void setMaxForce(double newtons) {
    if (newtons > 0) params_.fMaxN = newtons;
  }
  // Mute fades the whole output out (cue included) and back in; the drill keeps its state.
  void setMuted(bool muted) { muted_ = muted; }
  bool muted() const { return muted_; }
  // Starts the cue unless one is already sounding (a repeated warning must not click).
  void playWarningCue();
  bool cuePlaying() const { return cueFrame_ < cueFrames_; }
  int cueFrames() const { return cueFrames_; }

  // Renders `frames` frames of signed 16-bit PCM; every channel gets the same (mono) signal.
  void render(int16_t* interleaved, int frames, int channels);

  // FIVRS eq. 1: p_max - |F| / F_max, clamped to [p_min, p_max]; a frequency multiplier.
  static double pitchFactor(double forceN, const DrillSoundParams& params);
  // The whine's current (smoothed) fundamental in Hz; for tests and meters.
  double currentFrequencyHz() const { return params_.baseFrequencyHz * pitch_; }

 private:
  double nextSample();
  double drillSample();
  double cueSample();
  double noise();  // white, -1..1, from a fixed-seed xorshift (deterministic)

  DrillSoundParams params_;
  std::array<double, 4> harmonicGain_{};
  double rampStep_ = 0;       // envelope change per sample
  double pitchAlpha_ = 1;     // one-pole coefficient per sample
  double cueFadeStep_ = 0;
  double noiseAlpha_ = 1;
  double noiseGain_ = 1;
  int cueFrames_ = 0;

  bool running_ = false;
  bool muted_ = false;
  double forceN_ = 0;

  double drillGain_ = 0;   // 0..1, follows running_
  double masterGain_ = 1;  // 0..1, follows !muted_
  double pitch_ = 1;       // smoothed pitch factor
  double load_ = 0;        // smoothed |F| / F_max, 0..1: drives the grinding
  double phase_ = 0;       // whine phase in cycles, 0..1
  double tremoloPhase_ = 0;
  double noiseLow_ = 0;    // one-pole low-passed noise: grinding, not white hiss
  uint32_t rng_ = 1;
  int cueFrame_ = 0;
  double cuePhase_ = 0;
};

}  // namespace fivrs::sim
