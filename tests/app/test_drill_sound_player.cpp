// The drill sound player on whatever audio this machine has (usually none): construction and
// every call are harmless, availability is reported consistently, and where a device exists
// the sink really pulls samples.
#include <QPointer>
#include <QSignalSpy>
#include <QtTest>

#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "app/drilling/DrillSoundPlayer.h"

using namespace fivrs;

namespace {
void verifyConsistent(const DrillSoundPlayer& player) {
  QCOMPARE(player.available(), player.unavailableReason().isEmpty());
  if (player.available()) QVERIFY(!player.deviceName().isEmpty());
}
}  // namespace

class TestDrillSoundPlayer : public QObject {
  Q_OBJECT
 private slots:
  void reportsAvailabilityConsistently() {
    DrillSoundPlayer player;
    verifyConsistent(player);
    qInfo().noquote() << (player.available() ? "audio output: " + player.deviceName()
                                             : "no audio: " + player.unavailableReason());
    QVERIFY(!player.running());
    QVERIFY(!player.muted());
    QCOMPARE(player.cuttingForce(), 0.0);
  }

  void everyCallIsHarmless() {
    DrillSoundPlayer player;
    QSignalSpy changed(&player, &DrillSoundPlayer::availabilityChanged);
    const bool wasAvailable = player.available();
    player.setRunning(true);
    QVERIFY(player.running());
    player.setMaxForce(3.3);
    player.setMaxForce(-1);  // ignored
    player.setCuttingForce(2.5);
    QCOMPARE(player.cuttingForce(), 2.5);
    player.setCuttingForce(std::nan(""));
    player.setCuttingForce(-1e9);
    player.playWarningCue();
    player.playWarningCue();
    player.setMuted(true);
    QVERIFY(player.muted());
    QTest::qWait(200);  // let the audio thread pull a few blocks, if there is one
    player.setMuted(false);
    player.setCuttingForce(1.0);
    player.playWarningCue();
    QTest::qWait(200);
    player.setRunning(false);
    QVERIFY(!player.running());
    verifyConsistent(player);
    // It can only have been lost, at most once, with a reason.
    if (!wasAvailable) QCOMPARE(changed.count(), 0);
    QVERIFY(changed.count() <= 1);
    if (changed.count() == 1) {
      QCOMPARE(changed.at(0).at(0).toBool(), false);
      QVERIFY(!changed.at(0).at(1).toString().isEmpty());
    }
  }

  void pullsSamplesWhenADeviceExists() {
    DrillSoundPlayer player;
    if (!player.available()) {
      QCOMPARE(player.framesRendered(), qint64(0));
      QSKIP(qPrintable("no audio output here: " + player.unavailableReason()));
    }
    player.setRunning(true);
    QTRY_VERIFY_WITH_TIMEOUT(player.framesRendered() > 0 || !player.available(), 5000);
    verifyConsistent(player);
  }

  void settersAreSafeFromOtherThreads() {
    DrillSoundPlayer player;
    player.setRunning(true);
    std::atomic<bool> stop{false};
    double lastForce = -1;
    // The haptic loop writes the force at 1 kHz while the GUI toggles the rest.
    std::thread haptic([&] {
      for (int i = 0; !stop.load(); ++i) {
        lastForce = 0.01 * (i % 400 + 1);
        player.setCuttingForce(lastForce);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
    for (int i = 0; i < 20; ++i) {
      player.setMuted(i % 2 == 0);
      if (i % 5 == 0) player.playWarningCue();
      QTest::qWait(10);
    }
    stop = true;
    haptic.join();
    // The last value each side wrote is the one that stuck.
    QVERIFY(lastForce > 0);
    QCOMPARE(player.cuttingForce(), lastForce);
    QVERIFY(!player.muted());  // i = 19 unmuted
    QVERIFY(player.running());
    verifyConsistent(player);
  }

  void quickCreateAndDestroy() {
    // Destroyed before the audio thread even started the sink, and several at once.
    // ASan/LSan check the teardowns; here each player keeps its own state meanwhile.
    for (int i = 0; i < 5; ++i) {
      DrillSoundPlayer player;
      player.setRunning(true);
      QVERIFY(player.running());
    }
    std::vector<std::unique_ptr<DrillSoundPlayer>> players;
    for (int i = 0; i < 3; ++i) players.push_back(std::make_unique<DrillSoundPlayer>());
    players[1]->setMuted(true);
    QTest::qWait(50);
    for (auto& p : players) verifyConsistent(*p);
    QVERIFY(!players[0]->muted() && players[1]->muted() && !players[2]->muted());
    players.clear();
    QPointer<DrillSoundPlayer> child;
    {
      QObject parent;
      child = new DrillSoundPlayer({}, &parent);  // owned by a QObject parent, like in the app
      child->playWarningCue();
      verifyConsistent(*child);
    }
    QVERIFY(child.isNull());  // went with its parent
  }
};

QTEST_GUILESS_MAIN(TestDrillSoundPlayer)
#include "test_drill_sound_player.moc"
