// The drill sound as fivrs-session and the workstation play it, read sample by sample from its
// source without any audio device: the whine's pitch follows the cutting force by FIVRS eq. 1
// with F_max the connected device's maximum (set through the drilling session), mute silences
// it, and the warning cue sounds on request.
#include <QtTest>

#include <cmath>
#include <memory>
#include <vector>

#include "app/drilling/DrillSession.h"
#include "app/drilling/DrillSoundPlayer.h"
#include "app/drilling/DrillSoundSource.h"
#include "devices/SimulatedHapticDevice.h"
#include "model/Document.h"

using namespace fivrs;

namespace {

constexpr int kRate = 48000;

// `seconds` of mono samples, -1..1.
std::vector<double> read(DrillSoundSource& source, double seconds) {
  std::vector<int16_t> pcm(std::size_t(seconds * kRate));
  const qint64 got = source.read(reinterpret_cast<char*>(pcm.data()), qint64(pcm.size() * sizeof(int16_t)));
  std::vector<double> out;
  for (qint64 i = 0; i < got / qint64(sizeof(int16_t)); ++i) out.push_back(pcm[std::size_t(i)] / 32768.0);
  return out;
}

// Goertzel power at frequency f.
double power(const std::vector<double>& x, double f) {
  const double w = 2 * M_PI * f / kRate, c = 2 * std::cos(w);
  double s1 = 0, s2 = 0;
  for (double v : x) {
    const double s = v + c * s1 - s2;
    s2 = s1;
    s1 = s;
  }
  return s1 * s1 + s2 * s2 - c * s1 * s2;
}

// The whine's fundamental: the strongest frequency between 600 and 1500 Hz, 1 Hz steps.
double fundamentalHz(const std::vector<double>& x) {
  double best = 0, bestPower = -1;
  for (double f = 600; f <= 1500; f += 1) {
    const double p = power(x, f);
    if (p > bestPower) bestPower = p, best = f;
  }
  return best;
}

double rms(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v * v;
  return x.empty() ? 0 : std::sqrt(s / double(x.size()));
}

}  // namespace

class TestDrillSoundSource : public QObject {
  Q_OBJECT
 private slots:
  void pitchFollowsTheForceWithTheDevicesMaximum() {
    auto controls = std::make_shared<DrillSoundControls>();
    sim::DrillSoundParams params;
    params.sampleRate = kRate;
    DrillSoundSource source(controls, params, 1);
    QVERIFY(source.open(QIODevice::ReadOnly));
    QVERIFY(rms(read(source, 0.1)) < 1e-3);  // motor off: silence

    controls->running = true;
    read(source, 0.1);  // the start ramp and pitch smoothing settle
    const double base = params.baseFrequencyHz;  // 1333 Hz unloaded
    QVERIFY(std::abs(fundamentalHz(read(source, 0.25)) - base) <= 2);

    // 1 N on the default F_max (4 N): p = 1 - 1/4 = 0.75.
    controls->forceN = 1.0;
    read(source, 0.2);
    QVERIFY(std::abs(fundamentalHz(read(source, 0.25)) - 0.75 * base) <= 2);
    // A Touch's 3.3 N maximum: the same 1 N is a larger share, p = 1 - 1/3.3.
    controls->maxForceN = 3.3;
    read(source, 0.2);
    const double touch = fundamentalHz(read(source, 0.25));
    QVERIFY2(std::abs(touch - (1 - 1 / 3.3) * base) <= 2, qPrintable(QString::number(touch)));
    // Beyond F_max the pitch stops at p_min.
    controls->forceN = 10.0;
    read(source, 0.2);
    QVERIFY(std::abs(fundamentalHz(read(source, 0.25)) - params.pMin * base) <= 2);

    // Mute fades everything out; unmuted it is back.
    controls->muted = true;
    read(source, 0.1);
    QVERIFY(rms(read(source, 0.1)) < 1e-3);
    controls->muted = false;
    read(source, 0.1);
    QVERIFY(rms(read(source, 0.1)) > 0.05);
    QVERIFY(controls->framesRendered > 0);
  }

  void warningCueSounds() {
    auto controls = std::make_shared<DrillSoundControls>();
    sim::DrillSoundParams params;
    params.sampleRate = kRate;
    DrillSoundSource source(controls, params, 2);
    QVERIFY(source.open(QIODevice::ReadOnly));
    controls->cueRequests.fetch_add(1);
    std::vector<int16_t> pcm(2 * 4800);  // 100 ms stereo
    QCOMPARE(source.read(reinterpret_cast<char*>(pcm.data()), qint64(pcm.size() * 2)), qint64(pcm.size() * 2));
    std::vector<double> left;
    for (std::size_t i = 0; i < pcm.size(); i += 2) {
      QCOMPARE(pcm[i], pcm[i + 1]);  // the mono signal on both channels
      left.push_back(pcm[i] / 32768.0);
    }
    // The cue's high tone (2 kHz) with the drill off.
    QVERIFY(power(left, params.cueHighHz) > 100 * power(left, 1000.0));
  }

  // The drilling session hands the player its F_max: the connected device's maximum force.
  void sessionGivesTheDevicesMaximum() {
    Document doc;
    DrillSession session(&doc);
    DrillSoundPlayer player;
    session.setSound(&player);
    devices::SimulatedHapticDevice device;
    device.setMaxForceN(3.3);
    session.setHapticDevice(&device);
    QCOMPARE(session.parameters().maxForceN, 3.3);
    QCOMPARE(player.maxForce(), 3.3);
  }
};

QTEST_MAIN(TestDrillSoundSource)
#include "test_drill_sound_source.moc"
