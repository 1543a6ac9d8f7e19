// InputMixer: the drill's safety rules (pedal, toggle, disconnects) and the goal pose.
#include <QSignalSpy>
#include <QtTest>
#include <cmath>

#include "FakeDevices.h"
#include "devices/InputMixer.h"
#include "devices/KeyboardMouseDevice.h"
#include "devices/SimulatedHapticDevice.h"

using namespace fivrs;
using namespace fivrs::devices;
using fivrs::devices::test::FakeDevice;
using fivrs::devices::test::makePedal;

namespace {

bool near(const Vec3& a, const Vec3& b, double tol = 1e-9) {
  return std::abs(a[0] - b[0]) < tol && std::abs(a[1] - b[1]) < tol && std::abs(a[2] - b[2]) < tol;
}

}  // namespace

class TestDevicesMixer : public QObject {
  Q_OBJECT
 private slots:
  void noPedalDrillIsOffUntilToggled() {
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    KeyboardMouseDevice keyboard;
    mixer.addDevice(&keyboard);
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    QCOMPARE(out.read().speed, 0.0);
    QVERIFY(out.read().commandDeviceConnected);
    QVERIFY(!mixer.pedalAttached());

    QSignalSpy drill(&mixer, &InputMixer::drillOnChanged);
    mixer.setDefaultSpeed(0.6);
    mixer.toggleDrill();
    QVERIFY(out.read().drillOn);  // published at once, no tick needed
    QCOMPARE(out.read().speed, 0.6);
    mixer.tick(0.004);
    QVERIFY(out.read().drillOn);
    mixer.toggleDrill();
    QVERIFY(!out.read().drillOn);
    QCOMPARE(out.read().speed, 0.0);
    QCOMPARE(drill.count(), 2);
    QVERIFY(mixer.statusMessage().contains(QLatin1String("No foot pedal")));
  }

  void pedalPressTurnsTheDrillOnWithItsSpeed() {
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    auto* pedal = makePedal(&mixer);
    mixer.addDevice(pedal);
    QVERIFY(mixer.pedalAttached());
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    pedal->setPedal(0.03);  // below the threshold: resting foot
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    pedal->setPedal(0.7);
    mixer.tick(0.004);
    QVERIFY(out.read().drillOn);
    QCOMPARE(out.read().speed, 0.7);
    mixer.toggleDrill();  // the pedal alone commands the drill
    mixer.tick(0.004);
    QVERIFY(out.read().drillOn);
    pedal->setPedal(0.0);
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    mixer.toggleDrill();
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
  }

  // The required test.
  void pedalDisconnectStopsTheDrill() {
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    auto* pedal = makePedal(&mixer, QStringLiteral("USB pedal"));
    mixer.addDevice(pedal);
    mixer.tick(0.004);  // read once at rest: armed
    pedal->setPedal(1.0);
    mixer.tick(0.004);
    QVERIFY(out.read().drillOn);
    QCOMPARE(out.read().speed, 1.0);

    QSignalSpy lost(&mixer, &InputMixer::commandDeviceLost);
    pedal->unplug();
    // Published from the disconnect itself: the haptic thread's next read already sees it.
    bool fresh = false;
    const sim::DrillInput now = out.read(&fresh);
    QVERIFY(fresh);
    QVERIFY(!now.drillOn);
    QVERIFY(!now.commandDeviceConnected);
    QCOMPARE(now.speed, 0.0);
    QCOMPARE(lost.count(), 1);
    QVERIFY(lost.at(0).at(0).toString().contains(QLatin1String("USB pedal")));
    QVERIFY(mixer.statusMessage().contains(QLatin1String("disconnected")));

    for (int i = 0; i < 5; ++i) mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    QVERIFY(!out.read().commandDeviceConnected);

    // Back, with the foot still down: it stays off until released and pressed again.
    pedal->plug();
    pedal->setPedal(1.0);
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    QVERIFY(out.read().commandDeviceConnected);
    QVERIFY(mixer.statusMessage().contains(QLatin1String("Release")));
    pedal->setPedal(0.0);
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    pedal->setPedal(0.5);
    mixer.tick(0.004);
    QVERIFY(out.read().drillOn);
    QCOMPARE(out.read().speed, 0.5);
    QCOMPARE(lost.count(), 1);
  }

  // A reconnected pedal reads "released" until its first report arrives: that default must not
  // arm it, or a foot held down through the replug would start the drill on the first report.
  void reconnectDefaultsDoNotArmThePedal() {
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    auto* pedal = makePedal(&mixer);
    mixer.addDevice(pedal);
    mixer.tick(0.004);
    pedal->unplug();
    pedal->plug();  // published here with the default reading 0
    QVERIFY(!out.read().drillOn);
    pedal->setPedal(1.0);  // the first poll reads the pedal held down
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    pedal->setPedal(0.0);
    mixer.tick(0.004);
    pedal->setPedal(1.0);
    mixer.tick(0.004);
    QVERIFY(out.read().drillOn);
  }

  void pedalInErrorCountsAsGone() {
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    auto* pedal = makePedal(&mixer);
    mixer.addDevice(pedal);
    mixer.tick(0.004);
    pedal->setPedal(1.0);
    mixer.tick(0.004);
    QVERIFY(out.read().drillOn);
    pedal->fail(QStringLiteral("I/O error"));
    QVERIFY(!out.read().drillOn);
    QVERIFY(!out.read().commandDeviceConnected);
  }

  void destroyedPedalStopsTheDrill() {
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    auto* pedal = makePedal(nullptr);
    mixer.addDevice(pedal);
    mixer.tick(0.004);
    pedal->setPedal(1.0);
    mixer.tick(0.004);
    QVERIFY(out.read().drillOn);
    delete pedal;
    QVERIFY(!out.read().drillOn);
    QVERIFY(!out.read().commandDeviceConnected);
    QVERIFY(mixer.devices().isEmpty());
    mixer.tick(0.004);  // nothing dangling
    QVERIFY(!mixer.pedalAttached());
  }

  void pedalArrivingPressedMustBeReleasedFirst() {
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    auto* pedal = makePedal(nullptr);
    pedal->setPedal(0.9);  // stuck down, or a gamepad axis resting mid-way
    mixer.addDevice(pedal);
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    pedal->setPedal(0.0);
    mixer.tick(0.004);
    pedal->setPedal(0.9);
    mixer.tick(0.004);
    QVERIFY(out.read().drillOn);
    delete pedal;
  }

  void pedalArrivalCancelsTheToggle() {
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    mixer.toggleDrill();
    QVERIFY(out.read().drillOn);
    auto* pedal = makePedal(&mixer);
    mixer.addDevice(pedal);
    QVERIFY(!out.read().drillOn);
    mixer.removeDevice(pedal);  // a command device removed while attached counts as gone
    QVERIFY(!out.read().drillOn);
    QVERIFY(!out.read().commandDeviceConnected);
    mixer.toggleDrill();  // the user turns it on again: acknowledged
    QVERIFY(out.read().drillOn);
    QVERIFY(out.read().commandDeviceConnected);
  }

  void hapticDisconnectStopsTheDrill() {
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    SimulatedHapticDevice stylus;
    mixer.addDevice(&stylus);
    QVERIFY(mixer.hapticAttached());
    mixer.toggleDrill();
    mixer.tick(0.004);
    QVERIFY(out.read().drillOn);
    QSignalSpy lost(&mixer, &InputMixer::commandDeviceLost);
    stylus.unplug();
    QVERIFY(!out.read().drillOn);
    QVERIFY(!out.read().commandDeviceConnected);
    QCOMPARE(lost.count(), 1);
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);  // the toggle was cleared
    stylus.plugIn();
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    QVERIFY(out.read().commandDeviceConnected);
    mixer.toggleDrill();
    QVERIFY(out.read().drillOn);
  }

  void hapticDisconnectWithPedalHeldNeedsANewPress() {
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    SimulatedHapticDevice stylus;
    auto* pedal = makePedal(&mixer);
    mixer.addDevice(&stylus);
    mixer.addDevice(pedal);
    mixer.tick(0.004);
    pedal->setPedal(1.0);
    mixer.tick(0.004);
    QVERIFY(out.read().drillOn);
    stylus.unplug();
    QVERIFY(!out.read().drillOn);
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);  // foot still down
    pedal->setPedal(0.0);
    mixer.tick(0.004);
    pedal->setPedal(1.0);
    mixer.tick(0.004);
    QVERIFY(out.read().drillOn);
    QVERIFY(out.read().commandDeviceConnected);  // pressing again acknowledges the loss
  }

  void motionDeviceDisconnectOnlyStopsMotion() {
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    FakeDevice mouse(QStringLiteral("spacemouse"), DeviceKind::SpaceMouse, kMotion | kClutch);
    mixer.addDevice(&mouse);
    mixer.toggleDrill();
    mouse.setVelocity({10, 0, 0}, {0, 0, 0});
    mixer.tick(0.01);
    QVERIFY(near(out.read().goal.position, {0.1, 0, 0}));
    mouse.unplug();
    mixer.tick(0.01);
    QVERIFY(near(out.read().goal.position, {0.1, 0, 0}));
    QVERIFY(out.read().drillOn);
    QVERIFY(out.read().commandDeviceConnected);
  }

  void velocityIntegratesAndClutchHolds() {
    InputMixer mixer;
    FakeDevice mouse(QStringLiteral("spacemouse"), DeviceKind::SpaceMouse, kMotion | kClutch);
    mixer.addDevice(&mouse);
    mixer.setGoal(sim::Pose::fromTipAndAxis({1, 2, 3}, {0, 0, 1}));
    mouse.setVelocity({10, 0, -20}, {0, 0, 0});
    for (int i = 0; i < 10; ++i) mixer.tick(0.01);
    QVERIFY(near(mixer.current().goal.position, {2, 2, 1}, 1e-9));
    mouse.setClutch(true);
    mixer.tick(0.01);
    QVERIFY(mixer.current().clutch);
    QVERIFY(near(mixer.current().goal.position, {2, 2, 1}, 1e-9));
    mouse.setClutch(false);
    // A quarter turn about y tips the axis from +z to +x; the burr itself stays put.
    mouse.setVelocity({0, 0, 0}, {0, M_PI / 2, 0});
    for (int i = 0; i < 20; ++i) mixer.tick(0.05);
    QVERIFY(near(mixer.current().goal.axis(), {1, 0, 0}, 1e-9));
    QVERIFY(near(mixer.current().goal.position, {2, 2, 1}, 1e-9));
    // A stalled GUI thread never becomes a jump: dt is clamped to 50 ms.
    mouse.setVelocity({10, 0, 0}, {0, 0, 0});
    mixer.tick(5.0);
    QVERIFY(near(mixer.current().goal.position, {2.5, 2, 1}, 1e-9));
    mixer.setGoalBounds({0, 0, 0}, {2.6, 10, 10});
    mixer.tick(0.05);
    QCOMPARE(mixer.current().goal.position[0], 2.6);
  }

  void motionFrameRotatesVelocities() {
    InputMixer mixer;
    FakeDevice mouse(QStringLiteral("m"), DeviceKind::SpaceMouse, kMotion);
    mixer.addDevice(&mouse);
    // Camera turned a quarter about z: screen-right is LPS +y.
    mixer.setMotionFrame({0, 0, std::sin(M_PI / 4), std::cos(M_PI / 4)});
    mouse.setVelocity({10, 0, 0}, {0, 0, 0});
    mixer.tick(0.05);
    QVERIFY(near(mixer.current().goal.position, {0, 0.5, 0}, 1e-9));
  }

  void cameraModeMovesTheCameraNotTheDrill() {
    InputMixer mixer;
    FakeDevice mouse(QStringLiteral("m"), DeviceKind::SpaceMouse, kMotion);
    mixer.addDevice(&mouse);
    QSignalSpy camera(&mixer, &InputMixer::cameraMotion);
    mouse.setVelocity({5, 0, 0}, {0, 0.1, 0}, MotionTarget::Camera);
    mixer.tick(0.02);
    QCOMPARE(camera.count(), 1);
    QVERIFY(near(camera.at(0).at(0).value<Vec3>(), {5, 0, 0}));
    QVERIFY(near(mixer.current().goal.position, {0, 0, 0}));
  }

  void hapticPoseMapsThroughTheWorkspaceWithClutch() {
    InputMixer mixer;
    SimulatedHapticDevice stylus;
    mixer.addDevice(&stylus);
    HapticWorkspace ws;
    ws.scale = 2.0;
    ws.offsetMm = {10, 0, 0};
    mixer.setHapticWorkspace(ws);
    stylus.setStylusPose(sim::Pose::fromTipAndAxis({1, 2, 3}, {0, 0, 1}));
    mixer.tick(0.004);
    QVERIFY(near(mixer.current().goal.position, {12, 4, 6}));
    stylus.setClutch(true);
    stylus.setStylusPose(sim::Pose::fromTipAndAxis({5, 2, 3}, {0, 0, 1}));
    mixer.tick(0.004);
    QVERIFY(near(mixer.current().goal.position, {12, 4, 6}));  // held
    stylus.setClutch(false);
    mixer.tick(0.004);
    QVERIFY(near(mixer.current().goal.position, {12, 4, 6}));  // continues from the held goal
    stylus.setStylusPose(sim::Pose::fromTipAndAxis({6, 2, 3}, {0, 0, 1}));
    mixer.tick(0.004);
    QVERIFY(near(mixer.current().goal.position, {14, 4, 6}));
  }

  void scriptedStylusAndForces() {
    SimulatedHapticDevice stylus;
    stylus.setScript([](double t) { return sim::Pose::fromTipAndAxis({t, 0, 0}, {0, 0, 1}); }, false);
    stylus.advance(0.5);
    QCOMPARE(stylus.input().pose.position[0], 0.5);
    stylus.setMaxForceN(3.0);
    stylus.setForce({4, 0, 3});  // 5 N -> 3 N, same direction
    QVERIFY(near(stylus.lastForce(), {2.4, 0, 1.8}, 1e-12));
    stylus.setForce({NAN, 0, 0});
    QVERIFY(near(stylus.lastForce(), {0, 0, 0}));
    QCOMPARE(stylus.forceCommandCount(), quint64(2));
    stylus.unplug();
    stylus.setForce({1, 0, 0});
    QCOMPARE(stylus.forceCommandCount(), quint64(2));
    QVERIFY(near(stylus.lastForce(), {0, 0, 0}));
    QVERIFY(stylus.maxStiffnessNPerMm() > 0);
  }

  void burrRequestsCycleThroughTheSet() {
    InputMixer mixer;
    FakeDevice pedal(QStringLiteral("p"), DeviceKind::FootPedal, kPedal);
    mixer.addDevice(&pedal);
    mixer.setBurr({4.0, sim::BurrType::Cutting});
    QSignalSpy burr(&mixer, &InputMixer::burrChangeRequested);
    pedal.press(DeviceAction::BurrNext);
    pedal.press(DeviceAction::BurrNext);   // wraps 6 -> 1
    pedal.press(DeviceAction::BurrPrevious);
    pedal.press(DeviceAction::BurrTypeToggle);
    QCOMPARE(burr.count(), 4);
    QCOMPARE(burr.at(0).at(0).value<sim::Burr>().diameterMm, 6.0);
    QCOMPARE(burr.at(1).at(0).value<sim::Burr>().diameterMm, 1.0);
    QCOMPARE(burr.at(2).at(0).value<sim::Burr>().diameterMm, 6.0);
    QVERIFY(burr.at(3).at(0).value<sim::Burr>().type == sim::BurrType::Diamond);
  }

  void theIrrigationActionTogglesWhatTheSimulationReads() {
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    FakeDevice keys(QStringLiteral("k"), DeviceKind::Keyboard, kMotion);
    mixer.addDevice(&keys);
    QSignalSpy changed(&mixer, &InputMixer::irrigationChanged);
    keys.press(DeviceAction::IrrigationToggle);
    QVERIFY(mixer.irrigation());
    QVERIFY(out.read().irrigation);
    mixer.setIrrigation(true);  // no change, no signal
    keys.press(DeviceAction::IrrigationToggle);
    QVERIFY(!out.read().irrigation);
    QCOMPARE(changed.count(), 2);
  }

  void timerPollsDevices() {
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    FakeDevice pedal(QStringLiteral("p"), DeviceKind::FootPedal, kPedal);
    mixer.addDevice(&pedal);
    mixer.start(2);
    QTRY_VERIFY(pedal.polls > 3);
    pedal.setPedal(1.0);
    QTRY_VERIFY(out.read().drillOn);
    mixer.stop();
  }
};

QTEST_MAIN(TestDevicesMixer)
#include "test_devices_mixer.moc"
