#include "DrillSoundSynth.h"

#include <algorithm>
#include <cmath>

namespace fivrs::sim {

namespace {
constexpr double kTwoPi = 6.283185307179586;

// Moves `value` towards `target` by at most `step`: a linear fade that lands exactly on target,
// so a stopped or muted synth outputs exact zeros rather than a decaying tail.
double approach(double value, double target, double step) {
  if (value < target) return std::min(value + step, target);
  return std::max(value - step, target);
}

double perSample(double ms, int sampleRate) { return ms * 1e-3 * sampleRate; }

double wrap(double phase) { return phase >= 1.0 ? phase - std::floor(phase) : phase; }
}  // namespace

DrillSoundSynth::DrillSoundSynth(const DrillSoundParams& params) : params_(params) {
  params_.sampleRate = std::max(params_.sampleRate, 1000);
  if (!(params_.pMin <= params_.pMax)) params_.pMin = params_.pMax;
  const int sr = params_.sampleRate;

  double sum = 0;
  for (double a : params_.harmonics) sum += std::abs(a);
  for (size_t k = 0; k < harmonicGain_.size(); ++k)
    harmonicGain_[k] = sum > 0 ? params_.harmonics[k] / sum : 0.0;

  const double rampSamples = perSample(params_.rampMs, sr);
  rampStep_ = rampSamples >= 1 ? 1.0 / rampSamples : 1.0;
  const double tauSamples = perSample(params_.pitchSmoothingMs, sr);
  pitchAlpha_ = tauSamples > 0 ? 1.0 - std::exp(-1.0 / tauSamples) : 1.0;
  const double fadeSamples = perSample(params_.cueFadeMs, sr);
  cueFadeStep_ = fadeSamples >= 1 ? 1.0 / fadeSamples : 1.0;
  // Grinding is noise low-passed at ~3 kHz; the gain restores the white noise's RMS.
  noiseAlpha_ = 1.0 - std::exp(-kTwoPi * 3000.0 / sr);
  noiseGain_ = 1.0 / std::sqrt(noiseAlpha_ / (2.0 - noiseAlpha_));
  cueFrames_ = std::max(0, static_cast<int>(std::lround(perSample(params_.cueMs, sr))));
  cueFrame_ = cueFrames_;  // not playing
  rng_ = params_.noiseSeed != 0 ? params_.noiseSeed : 1u;  // xorshift must not start at 0
  pitch_ = params_.pMax;
}

double DrillSoundSynth::pitchFactor(double forceN, const DrillSoundParams& p) {
  if (std::isnan(forceN) || !(p.fMaxN > 0)) return p.pMax;
  const double lo = std::min(p.pMin, p.pMax);
  return std::clamp(p.pMax - std::abs(forceN) / p.fMaxN, lo, p.pMax);
}

void DrillSoundSynth::setCuttingForce(double newtons) { forceN_ = std::isnan(newtons) ? 0.0 : newtons; }

void DrillSoundSynth::playWarningCue() {
  if (cuePlaying()) return;
  cueFrame_ = 0;
  cuePhase_ = 0;  // starts at a zero crossing, and the fade-in covers the rest
}

void DrillSoundSynth::render(int16_t* interleaved, int frames, int channels) {
  if (!interleaved || frames <= 0 || channels <= 0) return;
  for (int f = 0; f < frames; ++f) {
    const double s = std::clamp(nextSample(), -1.0, 1.0);
    const auto pcm = static_cast<int16_t>(std::lround(s * 32767.0));
    for (int c = 0; c < channels; ++c) *interleaved++ = pcm;
  }
}

double DrillSoundSynth::nextSample() {
  const double targetPitch = pitchFactor(forceN_, params_);
  const double targetLoad = params_.fMaxN > 0 ? std::min(std::abs(forceN_) / params_.fMaxN, 1.0) : 0.0;
  if (drillGain_ <= 0) {
    // Silent: nothing to glide from, so a restart begins at the right pitch.
    pitch_ = targetPitch;
    load_ = targetLoad;
  } else {
    // Force arrives in steps (haptic or GUI rate); jumping the pitch would crackle.
    pitch_ += pitchAlpha_ * (targetPitch - pitch_);
    load_ += pitchAlpha_ * (targetLoad - load_);
  }
  // Nothing sounding: the mute gain may jump (muted before starting is silent at once).
  const bool silent = drillGain_ <= 0 && !cuePlaying();
  masterGain_ = silent ? (muted_ ? 0.0 : 1.0) : approach(masterGain_, muted_ ? 0.0 : 1.0, rampStep_);
  drillGain_ = approach(drillGain_, running_ ? 1.0 : 0.0, rampStep_);

  double s = 0;
  if (drillGain_ > 0) s += drillGain_ * drillSample();
  if (cuePlaying()) s += cueSample();
  return s * masterGain_;
}

double DrillSoundSynth::drillSample() {
  const int sr = params_.sampleRate;
  // Harmonics are multiples of one phase, so a pitch change never breaks any of them.
  double whine = 0;
  for (size_t k = 0; k < harmonicGain_.size(); ++k)
    if (harmonicGain_[k] != 0) whine += harmonicGain_[k] * std::sin(kTwoPi * double(k + 1) * phase_);
  phase_ = wrap(phase_ + params_.baseFrequencyHz * pitch_ / sr);

  // Cutting roughens the whine (tremolo at a rate unrelated to the whine) and adds grinding.
  const double wobble = 0.5 + 0.5 * std::sin(kTwoPi * tremoloPhase_);
  tremoloPhase_ = wrap(tremoloPhase_ + params_.chatterRateHz / sr);
  const double roughness = 1.0 - std::clamp(params_.chatterTremolo, 0.0, 1.0) * load_ * wobble;

  noiseLow_ += noiseAlpha_ * (noise() - noiseLow_);
  const double hiss = (params_.idleNoise + params_.chatterNoise * load_) * noiseGain_ * noiseLow_;

  return params_.volume * roughness * whine + hiss;
}

double DrillSoundSynth::cueSample() {
  const int sr = params_.sampleRate;
  // Fade in at the start and out at the end; the tone switch in the middle keeps the phase.
  const double fadeIn = std::min(1.0, cueFrame_ * cueFadeStep_);
  const double fadeOut = std::min(1.0, (cueFrames_ - 1 - cueFrame_) * cueFadeStep_);
  const double hz = cueFrame_ < cueFrames_ / 2 ? params_.cueHighHz : params_.cueLowHz;
  const double s = params_.cueVolume * std::min(fadeIn, fadeOut) * std::sin(kTwoPi * cuePhase_);
  cuePhase_ = wrap(cuePhase_ + hz / sr);
  ++cueFrame_;
  return s;
}

double DrillSoundSynth::noise() {
  rng_ ^= rng_ << 13;
  rng_ ^= rng_ >> 17;
  rng_ ^= rng_ << 5;
  return rng_ * (2.0 / 4294967295.0) - 1.0;
}

}  // namespace fivrs::sim
