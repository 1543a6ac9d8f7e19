// The drill sound synthesizer: FIVRS eq. 1 pitch, measured in the rendered signal; no clicks
// at start/stop/mute; silence when it should be silent; determinism; the warning cue.
#include <QtTest>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <vector>

#include "sim/DrillSoundSynth.h"

using namespace fivrs::sim;

namespace {
constexpr int kRate = 48000;
constexpr double kPi = 3.141592653589793;

int frames(double ms) { return static_cast<int>(ms * kRate / 1000.0); }

std::vector<int16_t> render(DrillSoundSynth& synth, int n, int channels = 1) {
  std::vector<int16_t> out(static_cast<size_t>(n) * channels);
  synth.render(out.data(), n, channels);
  return out;
}

// Hann-windowed DFT power at one frequency (any frequency, not only bins).
double power(const std::vector<int16_t>& s, double hz) {
  const size_t n = s.size();
  const std::complex<double> step = std::polar(1.0, -2.0 * kPi * hz / kRate);
  std::complex<double> rot(1.0, 0.0), acc(0.0, 0.0);
  for (size_t i = 0; i < n; ++i) {
    const double w = 0.5 - 0.5 * std::cos(2.0 * kPi * double(i) / double(n - 1));
    acc += w * double(s[i]) * rot;
    rot *= step;
  }
  return std::norm(acc);
}

// The strongest frequency between lo and hi: a coarse scan, then a fine one around the peak.
double dominantHz(const std::vector<int16_t>& s, double lo = 300, double hi = 3000) {
  double best = lo, bestPower = -1;
  for (double f = lo; f <= hi; f += 5) {
    const double p = power(s, f);
    if (p > bestPower) bestPower = p, best = f;
  }
  const double centre = best;
  for (double f = centre - 5; f <= centre + 5; f += 0.1) {
    const double p = power(s, f);
    if (p > bestPower) bestPower = p, best = f;
  }
  return best;
}

int maxJump(const std::vector<int16_t>& s, size_t from = 0, size_t to = size_t(-1)) {
  int jump = 0;
  to = std::min(to, s.size());
  for (size_t i = from + 1; i < to; ++i) jump = std::max(jump, std::abs(int(s[i]) - int(s[i - 1])));
  return jump;
}

bool allZero(const std::vector<int16_t>& s, size_t from = 0) {
  for (size_t i = from; i < s.size(); ++i)
    if (s[i] != 0) return false;
  return true;
}

// Mean power over a band, sampled every 50 Hz.
double bandPower(const std::vector<int16_t>& s, double lo, double hi) {
  double sum = 0;
  int count = 0;
  for (double f = lo; f <= hi; f += 50, ++count) sum += power(s, f);
  return sum / count;
}

// Steady whine at a given force: settled for 300 ms, then 500 ms returned.
std::vector<int16_t> steady(double forceN) {
  DrillSoundSynth synth;
  synth.setCuttingForce(forceN);
  synth.setRunning(true);
  render(synth, frames(300));
  return render(synth, frames(500));
}
}  // namespace

class TestDrillSound : public QObject {
  Q_OBJECT
 private slots:
  void pitchFactorFollowsEquation1() {
    const DrillSoundParams p;  // p_max 1, p_min 0.6, F_max 4 N
    QCOMPARE(DrillSoundSynth::pitchFactor(0.0, p), 1.0);
    QCOMPARE(DrillSoundSynth::pitchFactor(1.0, p), 0.75);
    QCOMPARE(DrillSoundSynth::pitchFactor(-1.0, p), 0.75);  // the magnitude counts
    // Linear: equal force steps, equal pitch steps.
    const double d1 = DrillSoundSynth::pitchFactor(0.4, p) - DrillSoundSynth::pitchFactor(0.0, p);
    const double d2 = DrillSoundSynth::pitchFactor(1.2, p) - DrillSoundSynth::pitchFactor(0.8, p);
    QVERIFY(std::abs(d1 + 0.1) < 1e-12);
    QVERIFY(std::abs(d2 + 0.1) < 1e-12);
    // Clamped at p_min from 1.6 N on.
    QCOMPARE(DrillSoundSynth::pitchFactor(1.6, p), 0.6);
    QCOMPARE(DrillSoundSynth::pitchFactor(3.0, p), 0.6);
    QCOMPARE(DrillSoundSynth::pitchFactor(1e9, p), 0.6);
    QCOMPARE(DrillSoundSynth::pitchFactor(std::nan(""), p), 1.0);

    DrillSoundParams q;
    q.pMax = 1.2;
    q.pMin = 0.5;
    q.fMaxN = 2.0;
    QVERIFY(std::abs(DrillSoundSynth::pitchFactor(1.0, q) - 0.7) < 1e-12);
    QCOMPARE(DrillSoundSynth::pitchFactor(5.0, q), 0.5);
    q.fMaxN = 0;  // no device maximum: no pitch change rather than a division by zero
    QCOMPARE(DrillSoundSynth::pitchFactor(1.0, q), 1.2);
  }

  void renderedPitchDropsByTheExpectedRatio() {
    const double base = DrillSoundParams().baseFrequencyHz;
    const double f0 = dominantHz(steady(0.0));
    QVERIFY2(std::abs(f0 / base - 1.0) < 0.01, qPrintable(QString::number(f0)));
    for (double force : {0.4, 0.8, 1.2, 3.0}) {
      const double expected = DrillSoundSynth::pitchFactor(force, DrillSoundParams());
      const double f = dominantHz(steady(force));
      const double ratio = f / f0;
      QVERIFY2(std::abs(ratio / expected - 1.0) < 0.02,
               qPrintable(QString("F=%1 N: ratio %2, expected %3").arg(force).arg(ratio).arg(expected)));
    }
  }

  void pitchGlidesInsteadOfJumping() {
    DrillSoundSynth synth;
    synth.setRunning(true);
    render(synth, frames(100));
    QVERIFY(std::abs(synth.currentFrequencyHz() - synth.params().baseFrequencyHz) < 1e-6);
    synth.setCuttingForce(1.6);
    render(synth, 48);  // 1 ms: a few % of the way, not all of it
    const double glide = synth.currentFrequencyHz() / synth.params().baseFrequencyHz;
    QVERIFY2(glide < 0.99 && glide > 0.9, qPrintable(QString::number(glide)));
    render(synth, frames(300));
    QVERIFY(std::abs(synth.currentFrequencyHz() / synth.params().baseFrequencyHz - 0.6) < 1e-3);
  }

  void noClicksWhenStartingStoppingOrMuting() {
    // Reference: the largest step of the free-running whine (highest pitch, so largest steps).
    const int steadyJump = maxJump(steady(0.0));
    QVERIFY(steadyJump > 500);
    const int bound = steadyJump + steadyJump / 20;

    DrillSoundSynth synth;
    synth.setRunning(true);
    const auto start = render(synth, frames(40));
    QVERIFY2(std::abs(start[0]) < 50, "the first sample must start near zero");
    QVERIFY2(maxJump(start) <= bound, qPrintable(QString::number(maxJump(start))));
    synth.setRunning(false);
    const auto stop = render(synth, frames(40));
    QVERIFY(std::abs(int(stop[0]) - int(start.back())) <= bound);
    QVERIFY2(maxJump(stop) <= bound, qPrintable(QString::number(maxJump(stop))));

    // While cutting, the grinding noise has steps of its own: compare with steady cutting.
    const int cuttingJump = maxJump(steady(2.0));
    const int cuttingBound = cuttingJump + cuttingJump / 20;
    synth.setRunning(true);
    synth.setCuttingForce(2.0);
    render(synth, frames(50));
    synth.setMuted(true);
    const auto mute = render(synth, frames(40));
    synth.setMuted(false);
    const auto unmute = render(synth, frames(40));
    QVERIFY2(maxJump(mute) <= cuttingBound, qPrintable(QString::number(maxJump(mute))));
    QVERIFY2(maxJump(unmute) <= cuttingBound, qPrintable(QString::number(maxJump(unmute))));
    QVERIFY(std::abs(unmute[0]) < 50);
  }

  void silentWhenStoppedOrMuted() {
    DrillSoundSynth idle;
    QVERIFY(allZero(render(idle, frames(100))));

    DrillSoundSynth muted;
    muted.setMuted(true);
    muted.setRunning(true);
    muted.setCuttingForce(2.0);
    QVERIFY(allZero(render(muted, frames(100))));
    muted.playWarningCue();  // mute silences the cue too
    QVERIFY(allZero(render(muted, frames(200))));

    DrillSoundSynth stopped;
    stopped.setRunning(true);
    QVERIFY(!allZero(render(stopped, frames(100))));
    stopped.setRunning(false);
    // Exactly silent once the 20 ms fade is over.
    QVERIFY(allZero(render(stopped, frames(100)), size_t(frames(20) + 1)));

    DrillSoundSynth mutedLater;
    mutedLater.setRunning(true);
    render(mutedLater, frames(50));
    mutedLater.setMuted(true);
    QVERIFY(allZero(render(mutedLater, frames(100)), size_t(frames(20) + 1)));
    QVERIFY(mutedLater.muted() && mutedLater.running());
    mutedLater.setMuted(false);
    QVERIFY(!allZero(render(mutedLater, frames(50))));
  }

  void deterministicAndIndependentOfBlockSize() {
    auto script = [](std::vector<int> blocks) {
      DrillSoundSynth synth;
      std::vector<int16_t> all;
      int rendered = 0;
      for (int block : blocks) {
        // The same calls at the same frame positions, whatever the blocks.
        std::vector<int16_t> out(static_cast<size_t>(block) * 2);
        for (int f = 0; f < block; ++f) {
          const int t = rendered + f;
          if (t == 0) synth.setRunning(true);
          if (t == 4800) synth.setCuttingForce(2.5);
          if (t == 7000) synth.playWarningCue();
          if (t == 12000) synth.setRunning(false);
          synth.render(out.data() + 2 * f, 1, 2);
        }
        rendered += block;
        all.insert(all.end(), out.begin(), out.end());
      }
      return all;
    };
    const auto a = script({16000});
    const auto b = script({16000});
    const auto c = script({1, 511, 4096, 333, 11059});
    QCOMPARE(a.size(), size_t(32000));
    QVERIFY(a == b);
    QVERIFY(a == c);
    for (size_t i = 0; i < a.size(); i += 2) QCOMPARE(a[i], a[i + 1]);  // both channels alike

    DrillSoundSynth whole, pieces;
    for (auto* s : {&whole, &pieces}) s->setRunning(true), s->setCuttingForce(1.0);
    const auto w = render(whole, 3000);
    std::vector<int16_t> p;
    for (int n : {1000, 7, 1993}) {
      const auto part = render(pieces, n);
      p.insert(p.end(), part.begin(), part.end());
    }
    QVERIFY(w == p);
  }

  void cuttingAddsGrinding() {
    // Above every harmonic of the whine only the noise is left: it grows with the load.
    const double free = bandPower(steady(0.0), 6000, 7000);
    const double cutting = bandPower(steady(2.0), 6000, 7000);
    QVERIFY2(cutting > 4 * free, qPrintable(QString("%1 vs %2").arg(cutting).arg(free)));
  }

  void warningCueIsTwoTonesAndShort() {
    const DrillSoundParams p;
    DrillSoundSynth synth;
    QVERIFY(!synth.cuePlaying());
    synth.playWarningCue();
    QVERIFY(synth.cuePlaying());
    const auto cue = render(synth, frames(250));
    QVERIFY(!synth.cuePlaying());
    QCOMPARE(synth.cueFrames(), frames(p.cueMs));
    QVERIFY(allZero(cue, size_t(frames(p.cueMs))));
    const std::vector<int16_t> high(cue.begin() + frames(5), cue.begin() + frames(70));
    const std::vector<int16_t> low(cue.begin() + frames(80), cue.begin() + frames(145));
    QVERIFY(std::abs(dominantHz(high, 500, 4000) - p.cueHighHz) < 20);
    QVERIFY(std::abs(dominantHz(low, 500, 4000) - p.cueLowHz) < 20);
    QVERIFY(std::abs(cue[0]) < 50 && std::abs(cue[frames(p.cueMs) - 1]) < 50);
    // Click-free: no step larger than the 2 kHz tone's own.
    const double toneStep = p.cueVolume * 32767 * 2 * kPi * p.cueHighHz / kRate;
    QVERIFY(maxJump(cue) <= toneStep * 1.05);

    // Mixed over a running drill, and a retrigger while it sounds changes nothing.
    DrillSoundSynth plain, withCue, retriggered;
    for (auto* s : {&plain, &withCue, &retriggered}) s->setRunning(true), render(*s, frames(50));
    withCue.playWarningCue();
    retriggered.playWarningCue();
    const auto a = render(plain, frames(60));
    const auto b = render(withCue, frames(60));
    render(retriggered, frames(30));
    retriggered.playWarningCue();
    const auto rest = render(retriggered, frames(30));
    QVERIFY(std::equal(rest.begin(), rest.end(), b.begin() + frames(30)));
    std::vector<int16_t> diff(a.size());
    for (size_t i = 0; i < a.size(); ++i) diff[i] = static_cast<int16_t>(b[i] - a[i]);
    QVERIFY(std::abs(dominantHz(diff, 500, 4000) - p.cueHighHz) < 30);
  }

  void renderIgnoresEmptyRequests() {
    DrillSoundSynth synth;
    synth.setRunning(true);
    int16_t sentinel[4] = {7, 7, 7, 7};
    synth.render(sentinel, 0, 2);
    synth.render(sentinel, 2, 0);
    synth.render(nullptr, 2, 2);
    QCOMPARE(sentinel[0], int16_t(7));
    synth.setCuttingForce(std::nan(""));
    QCOMPARE(synth.cuttingForce(), 0.0);
  }
};

QTEST_APPLESS_MAIN(TestDrillSound)
#include "test_drill_sound.moc"
