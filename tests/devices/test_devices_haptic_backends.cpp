// The OpenHaptics and Force Dimension back-ends against stand-ins of their vendor libraries
// (standin/, built by the tests; no SDK, no device): the stylus trajectory the stand-in plays
// reaches the drill goal through the workspace mapping, forces arrive in the device frame within
// the device's maximum, device errors stop the drill in the next tick with what to do, and a
// missing library or function is a sentence.
#include <QSignalSpy>
#include <QtTest>
#include <cmath>
#include <thread>
#include <vector>

#include "StandIns.h"
#include "devices/DeviceMonitor.h"
#include "devices/InputMixer.h"
#include "devices/PoseMath.h"
#include "sim/streams/PoseGlm.h"

using namespace fivrs;
using namespace fivrs::devices;
using fivrs::devices::test::StandIn;

namespace {

const StandIn& standIn(int which) {
  return which == 0 ? test::openHapticsStandIn() : test::forceDimensionStandIn();
}

bool near(const Vec3& a, const Vec3& b, double tol = 1e-9) {
  return std::abs(a[0] - b[0]) < tol && std::abs(a[1] - b[1]) < tol && std::abs(a[2] - b[2]) < tol;
}

FivrsStandInSample sampleOf(const Pose& p, unsigned buttons) {
  FivrsStandInSample s{};
  for (int i = 0; i < 3; ++i) s.positionMm[i] = p.position[std::size_t(i)];
  const glm::dmat3 m = glm::mat3_cast(sim::toGlm(p.rotation));
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s.rotation[r * 3 + c] = m[c][r];
  s.buttons = buttons;
  return s;
}

// A stylus sweeping a curve and tilting, in the device frame; button 1 held in [clutchFrom, clutchTo).
std::vector<Pose> trajectory(int n) {
  std::vector<Pose> out;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    Pose p;
    p.position = {30 * std::sin(t), 12 * std::cos(t) - 12, 5 + 0.1 * i};
    p.rotation = quatFromRotationVector({0.3 * std::sin(t), 0.2, 0.0});
    out.push_back(p);
  }
  return out;
}

std::vector<Vec3> recordedForces(const StandIn& s) {
  const int n = s.forces(nullptr, 0);
  std::vector<double> xyz(std::size_t(3 * n));
  s.forces(xyz.data(), n);
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) out.push_back({xyz[std::size_t(3 * i)], xyz[std::size_t(3 * i + 1)], xyz[std::size_t(3 * i + 2)]});
  return out;
}

void addBackends() {
  QTest::addColumn<int>("backend");
  QTest::newRow("OpenHaptics") << 0;
  QTest::newRow("Force Dimension") << 1;
}

HapticWorkspace tiltedWorkspace() {
  HapticWorkspace w;
  w.scale = 0.5;
  w.offsetMm = {10, -20, 30};
  w.rotation = quatFromRotationVector({0.0, 0.0, M_PI / 6});  // 30 degrees about z
  return w;
}

}  // namespace

class TestDevicesHapticBackends : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    test::openHapticsStandIn().reset();
    test::forceDimensionStandIn().reset();
  }

  void opensWithTheModelsLimitsAndClosesCleanly_data() { addBackends(); }
  void opensWithTheModelsLimitsAndClosesCleanly() {
    QFETCH(int, backend);
    const StandIn& s = standIn(backend);
    s.setModel(backend == 0 ? 2.5 : 60.0);  // a 2.5 N Touch; a Falcon (8 N on its data sheet)
    QString error;
    auto device = s.open(s.library, &error);
    QVERIFY2(device, qPrintable(error));
    QVERIFY(device->isConnected());
    QCOMPARE(device->kind(), DeviceKind::HapticDevice);
    QCOMPARE(device->maxForceN(), backend == 0 ? 2.5 : 8.0);
    QVERIFY(device->maxStiffnessNPerMm() > 0);
    QVERIFY(!device->displayName().isEmpty());
    QTRY_VERIFY((s.state() & 7) == 7);  // open, servo running, forces enabled
    device.reset();
    QCOMPARE(s.state() & 5, 0);  // closed, forces off
  }

  void servoRunsAtTheDevicesRate_data() { addBackends(); }
  void servoRunsAtTheDevicesRate() {
    QFETCH(int, backend);
    const StandIn& s = standIn(backend);
    QString error;
    auto device = s.open(s.library, &error);
    QVERIFY2(device, qPrintable(error));
    const long long before = s.frames();
    QElapsedTimer clock;
    clock.start();
    QTest::qWait(400);
    const double hz = double(s.frames() - before) / (double(clock.nsecsElapsed()) * 1e-9);
    qInfo("%s servo: %.0f Hz", s.name, hz);
    // 1 kHz paced, never free-running; generous below for a loaded (sanitizer) machine.
    QVERIFY2(hz > 200 && hz < 1300, qPrintable(QString::number(hz)));
  }

  // Frames are stepped: after each step the stand-in has served exactly `frames` samples.
  void drillGoalFollowsTheTrajectoryThroughTheMapping_data() { addBackends(); }
  void drillGoalFollowsTheTrajectoryThroughTheMapping() {
    QFETCH(int, backend);
    const StandIn& s = standIn(backend);
    const int n = 240, clutchFrom = 120, clutchTo = 160;
    const std::vector<Pose> path = trajectory(n);
    std::vector<FivrsStandInSample> samples;
    for (int i = 0; i < n; ++i) samples.push_back(sampleOf(path[std::size_t(i)], i >= clutchFrom && i < clutchTo ? 1u : 0u));
    s.setTrajectory(samples.data(), n);
    s.setStepped(1);
    QString error;
    auto device = s.open(s.library, &error);
    QVERIFY2(device, qPrintable(error));
    device->setStallTimeoutMs(0);  // stepped: the test decides when frames come

    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    mixer.addDevice(device.get());
    const HapticWorkspace ws = tiltedWorkspace();
    mixer.setHapticWorkspace(ws);
    Vec3 heldGoal{0, 0, 0}, anchorOffset{0, 0, 0};
    for (int tick = 0; tick < n / 4; ++tick) {
      QVERIFY(s.step(4));  // 1 kHz servo, 250 Hz mixer
      mixer.tick(0.004);
      const int frame = int(s.frames()) - 1;
      const Pose expected = ws.toPatient(path[std::size_t(frame)]);
      const sim::DrillInput in = out.read();
      const bool clutched = frame >= clutchFrom && frame < clutchTo;
      QCOMPARE(in.clutch, clutched);
      if (frame < clutchFrom) {
        QVERIFY2(near(in.goal.position, expected.position), qPrintable(QStringLiteral("frame %1").arg(frame)));
        QVERIFY(near(in.goal.axis(), expected.axis(), 1e-9));
        heldGoal = in.goal.position;
      } else if (clutched) {
        QVERIFY2(near(in.goal.position, heldGoal), "the goal holds while the stylus is clutched");
      } else {
        // Released: the offset was re-computed at the release, and the drill moves on from the held goal.
        if (anchorOffset == Vec3{0, 0, 0}) {
          anchorOffset = sub(heldGoal, expected.position);
          QVERIFY(norm(anchorOffset) > 1.0);  // the stylus did move while clutched
        }
        QVERIFY2(near(in.goal.position, add(expected.position, anchorOffset)), qPrintable(QStringLiteral("frame %1").arg(frame)));
      }
    }
    QVERIFY(near(out.read().goal.position, add(ws.toPatient(path.back()).position, anchorOffset)));
  }

  void buttonOneClutchesButtonTwoMovesTheCamera_data() { addBackends(); }
  void buttonOneClutchesButtonTwoMovesTheCamera() {
    QFETCH(int, backend);
    const StandIn& s = standIn(backend);
    const FivrsStandInSample samples[] = {sampleOf({}, 0u), sampleOf({}, 1u), sampleOf({}, 2u), sampleOf({}, 3u)};
    s.setTrajectory(samples, 4);
    s.setStepped(1);
    QString error;
    auto device = s.open(s.library, &error);
    QVERIFY2(device, qPrintable(error));
    device->setStallTimeoutMs(0);
    const bool expected[4][2] = {{false, false}, {true, false}, {false, true}, {true, true}};
    for (int i = 0; i < 4; ++i) {
      QVERIFY(s.step(1));
      device->poll();
      QCOMPARE(device->buttons(), uint32_t(i));
      QCOMPARE(device->input().clutch, expected[i][0]);
      QCOMPARE(device->input().camera, expected[i][1]);
    }
  }

  void forcesArriveInTheDeviceFrameWithinTheMaximum_data() { addBackends(); }
  void forcesArriveInTheDeviceFrameWithinTheMaximum() {
    QFETCH(int, backend);
    const StandIn& s = standIn(backend);
    s.setStepped(1);
    QString error;
    auto device = s.open(s.library, &error);
    QVERIFY2(device, qPrintable(error));
    device->setStallTimeoutMs(0);
    InputMixer mixer;
    mixer.addDevice(device.get());
    const HapticWorkspace ws = tiltedWorkspace();
    mixer.setHapticWorkspace(ws);
    const double maxN = device->maxForceN();

    // The simulation's force is in the patient frame; the device must get R^-1 f.
    const Vec3 patientForce{0.8, -0.3, 0.5};
    device->setForce(patientForce);  // as the haptic thread does
    QVERIFY(s.step(2));
    std::vector<Vec3> f = recordedForces(s);
    QVERIFY(!f.empty());
    const Vec3 expected = ws.forceToDevice(patientForce);
    QVERIFY2(near(f.back(), expected, 1e-12), qPrintable(QStringLiteral("%1 %2 %3").arg(f.back()[0]).arg(f.back()[1]).arg(f.back()[2])));
    QVERIFY(!near(expected, patientForce, 1e-3));  // the rotation did something
    QVERIFY(near(sim::rotate(ws.rotation, f.back()), patientForce, 1e-12));

    // Far beyond the maximum, in many directions: clamped, direction kept.
    for (int i = 0; i < 50; ++i) {
      const double a = 0.37 * i, b = 0.91 * i;
      const Vec3 big{40 * std::cos(a) * std::sin(b), 40 * std::sin(a) * std::sin(b), 40 * std::cos(b)};
      device->setForce(big);
      QVERIFY(s.step(1));
      const Vec3 got = recordedForces(s).back();
      QVERIFY(std::abs(norm(got) - maxN) < 1e-9);
      QVERIFY(near(scale(got, 1.0 / maxN), scale(ws.forceToDevice(big), 1.0 / norm(big)), 1e-9));
    }
    device->setForce({NAN, 0, 0});
    QVERIFY(s.step(1));
    QVERIFY((recordedForces(s).back() == Vec3{0, 0, 0}));
    for (const Vec3& got : recordedForces(s)) QVERIFY(norm(got) <= maxN + 1e-9);

    // A force nobody renews (the simulation stopped) is not held: zero after 100 ms.
    device->setForce(patientForce);
    QVERIFY(s.step(1));
    QVERIFY(norm(recordedForces(s).back()) > 0.5);
    QTest::qWait(HapticServoDevice::kStaleForceMs + 50);
    QVERIFY(s.step(1));
    QVERIFY((recordedForces(s).back() == Vec3{0, 0, 0}));
  }

  void communicationErrorStopsTheDrillWithinOneTick_data() { addBackends(); }
  void communicationErrorStopsTheDrillWithinOneTick() {
    QFETCH(int, backend);
    const StandIn& s = standIn(backend);
    s.setStepped(1);
    QString error;
    auto device = s.open(s.library, &error);
    QVERIFY2(device, qPrintable(error));
    device->setStallTimeoutMs(0);
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    mixer.addDevice(device.get());
    QSignalSpy lost(&mixer, &InputMixer::commandDeviceLost);
    mixer.toggleDrill();
    for (int i = 0; i < 5; ++i) {
      device->setForce({0.5, 0, 0});
      QVERIFY(s.step(4));
      mixer.tick(0.004);
    }
    QVERIFY(out.read().drillOn);

    // Mid-run, the device stops answering.
    s.injectError(s.communicationError, -1);
    QVERIFY(s.step(1));
    QTRY_VERIFY(device->faulted());  // the servo loop saw it; the GUI thread has not yet
    const std::size_t forcesAtFault = recordedForces(s).size();
    QVERIFY(out.read().drillOn);
    mixer.tick(0.004);  // one tick
    QVERIFY(!out.read().drillOn);
    QVERIFY(!out.read().commandDeviceConnected);
    QCOMPARE(device->connectionState(), ConnectionState::Error);
    QCOMPARE(lost.count(), 1);
    const QString message = lost.at(0).at(0).toString();
    QVERIFY2(message.contains(QLatin1String("Communication with the haptic device was lost")), qPrintable(message));
    QVERIFY2(message.contains(QLatin1String("Check its cable")), qPrintable(message));
    QVERIFY2(message.contains(backend == 0 ? QLatin1String("HD_COMM_ERROR") : QLatin1String("DHD_ERROR_COM")), qPrintable(message));
    QVERIFY2(mixer.statusMessage().contains(QLatin1String("drill toggle")), qPrintable(mixer.statusMessage()));
    QCOMPARE(s.state() & 1, 0);  // the back-end closed the device
    const std::vector<Vec3> after = recordedForces(s);
    for (std::size_t i = forcesAtFault; i < after.size(); ++i) QVERIFY(after[i] == (Vec3{0, 0, 0}));  // only zeroing

    // Answering again: the monitor's re-scan reopens it; the drill waits for the user.
    QVERIFY(device->reconnect({}));
    QVERIFY(device->isConnected());
    QVERIFY(s.step(1));
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    QVERIFY(out.read().commandDeviceConnected);
    mixer.toggleDrill();
    QVERIFY(out.read().drillOn);
  }

  void otherDeviceErrorsSayWhatToDo_data() {
    QTest::addColumn<int>("backend");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("says");
    QTest::newRow("Touch: warm motors") << 0 << 0x0200 << QStringLiteral("too warm");
    QTest::newRow("Touch: device fault") << 0 << 0x0300 << QStringLiteral("Switch it off and on");
    QTest::newRow("DHD: not ready") << 1 << 12 << QStringLiteral("not calibrated");
    QTest::newRow("DHD: timeout") << 1 << 7 << QStringLiteral("Communication with the haptic device was lost");
  }
  void otherDeviceErrorsSayWhatToDo() {
    QFETCH(int, backend);
    QFETCH(int, code);
    QFETCH(QString, says);
    const StandIn& s = standIn(backend);
    s.setStepped(1);
    QString error;
    auto device = s.open(s.library, &error);
    QVERIFY2(device, qPrintable(error));
    device->setStallTimeoutMs(0);
    s.injectError(code, -1);
    QVERIFY(s.step(1));
    QTRY_VERIFY(device->faulted());
    device->poll();
    QCOMPARE(device->connectionState(), ConnectionState::Error);
    QVERIFY2(device->statusMessage().contains(says), qPrintable(device->statusMessage()));
  }

  void touchThatNeedsTheInkwellIsNotCalibrated() {
    const StandIn& s = test::openHapticsStandIn();
    s.setStepped(1);
    QString error;
    auto device = s.open(s.library, &error);
    QVERIFY2(device, qPrintable(error));
    device->setStallTimeoutMs(0);
    fivrs_standin_hd_set_calibration(0x5001);  // drift HD corrects itself: keeps running
    QVERIFY(s.step(2));
    device->poll();
    QVERIFY(device->isConnected());
    fivrs_standin_hd_set_calibration(0x5002);  // needs the user
    QVERIFY(s.step(1));
    QTRY_VERIFY(device->faulted());
    device->poll();
    QCOMPARE(device->connectionState(), ConnectionState::Error);
    QVERIFY2(device->statusMessage().contains(QLatin1String("inkwell")), qPrintable(device->statusMessage()));
    device.reset();
    // Opening a device that needs manual calibration is refused with the same advice.
    QVERIFY(!s.open(s.library, &error));
    QVERIFY2(error.contains(QLatin1String("not calibrated")), qPrintable(error));
  }

  void stalledServoCountsAsLostCommunication() {
    const StandIn& s = test::openHapticsStandIn();
    s.setStepped(1);  // and never stepped: HD's scheduler stops calling back
    QString error;
    auto device = s.open(s.library, &error);
    QVERIFY2(device, qPrintable(error));
    device->setStallTimeoutMs(100);
    device->poll();
    QVERIFY(device->isConnected());
    QTest::qWait(200);
    device->poll();
    QCOMPARE(device->connectionState(), ConnectionState::Error);
    QVERIFY2(device->statusMessage().contains(QLatin1String("no position from the device")), qPrintable(device->statusMessage()));
  }

  void missingLibraryOrFunctionIsASentence_data() { addBackends(); }
  void missingLibraryOrFunctionIsASentence() {
    QFETCH(int, backend);
    const StandIn& s = standIn(backend);
    QString error;
    QVERIFY(!s.open(QStringLiteral("/nonexistent/fivrs/libvendor.so"), &error));
    QVERIFY2(error.contains(QLatin1String("could not be loaded")), qPrintable(error));
    QVERIFY2(error.contains(QLatin1String("/nonexistent/fivrs/libvendor.so")), qPrintable(error));
    QVERIFY2(error.contains(backend == 0 ? QLatin1String("FIVRS_HD_LIBRARY") : QLatin1String("FIVRS_DHD_LIBRARY")), qPrintable(error));
    // The other vendor's library loads but lacks the functions.
    const StandIn& other = standIn(1 - backend);
    QVERIFY(!s.open(other.library, &error));
    QVERIFY2(error.contains(backend == 0 ? QLatin1String("has no function hdInitDevice") : QLatin1String("has no function dhdOpen")),
             qPrintable(error));
  }

  void deviceThatDoesNotOpenIsASentence_data() { addBackends(); }
  void deviceThatDoesNotOpenIsASentence() {
    QFETCH(int, backend);
    const StandIn& s = standIn(backend);
    s.setOpenError(backend == 0 ? 0x0302 : 5);  // HD_COMM_ERROR; DHD_ERROR_NO_DEVICE_FOUND
    QString error;
    QVERIFY(!s.open(s.library, &error));
    QVERIFY2(error.contains(QLatin1String("could be opened")), qPrintable(error));
    QVERIFY2(error.contains(backend == 0 ? QLatin1String("HD_COMM_ERROR") : QLatin1String("DHD_ERROR_NO_DEVICE_FOUND")), qPrintable(error));
    QCOMPARE(s.state() & 1, 0);
  }

  // What makes `fivrs` pick up a Touch or a Force Dimension device: the monitor creates a back-end
  // whose library loads and whose device opens, and reopens it after an error.
  void monitorPicksUpBothBackEndsAndReopensAfterAnError() {
    DeviceMonitorOptions o;
    o.hid = false;
    o.joysticks = false;
    o.libusbHotplug = false;
    o.openHapticsLibrary = test::openHapticsStandIn().library;
    o.forceDimensionLibrary = test::forceDimensionStandIn().library;
    DeviceMonitor monitor(o);
    QSignalSpy added(&monitor, &DeviceMonitor::deviceAdded);
    monitor.start();
    QCOMPARE(added.count(), 2);
    HapticServoDevice* touch = nullptr;
    for (InputDevice* d : monitor.devices()) {
      QVERIFY(qobject_cast<HapticDevice*>(d));
      QVERIFY2(d->isConnected(), qPrintable(d->statusMessage()));
      if (d->id() == QLatin1String("haptic:openhaptics:default")) touch = qobject_cast<HapticServoDevice*>(d);
    }
    QVERIFY(touch);
    QCOMPARE(touch->displayName(), QStringLiteral("Touch (stand-in)"));
    QVERIFY2(monitor.hapticStatus().join(QLatin1Char('\n')).contains(QLatin1String("OpenHaptics: Touch (stand-in)")),
             qPrintable(monitor.hapticStatus().join(QLatin1Char('\n'))));

    test::openHapticsStandIn().injectError(0x0302, -1);
    QTRY_VERIFY(touch->faulted());
    touch->poll();
    QCOMPARE(touch->connectionState(), ConnectionState::Error);
    monitor.rescan();  // the device answers again
    QVERIFY2(touch->isConnected(), qPrintable(touch->statusMessage()));
    QCOMPARE(added.count(), 2);  // the same device, reopened
    QCOMPARE(monitor.devices().size(), qsizetype(2));
    monitor.stop();
  }

  void monitorSaysWhyThereIsNoHapticDevice() {
    DeviceMonitorOptions o;
    o.hid = false;
    o.joysticks = false;
    o.libusbHotplug = false;
    o.openHapticsLibrary = QStringLiteral("/nonexistent/libHD.so");
    o.forceDimensionLibrary = QStringLiteral("/nonexistent/libdhd.so");
    DeviceMonitor monitor(o);
    monitor.start();
    QVERIFY(monitor.devices().isEmpty());
    const QStringList status = monitor.hapticStatus();
    QCOMPARE(status.size(), qsizetype(2));
    QVERIFY2(status[0].startsWith(QLatin1String("OpenHaptics: The OpenHaptics library '/nonexistent/libHD.so' could not be loaded")),
             qPrintable(status[0]));
    QVERIFY2(status[1].contains(QLatin1String("FIVRS_DHD_LIBRARY")), qPrintable(status[1]));
    monitor.stop();

    // The environment variable names the library when the options do not.
    qputenv("FIVRS_DHD_LIBRARY", test::forceDimensionStandIn().library.toLocal8Bit());
    o.forceDimensionLibrary.clear();
    DeviceMonitor fromEnvironment(o);
    fromEnvironment.start();
    qunsetenv("FIVRS_DHD_LIBRARY");
    QCOMPARE(fromEnvironment.devices().size(), qsizetype(1));
    QVERIFY(fromEnvironment.devices().at(0)->isConnected());
    fromEnvironment.stop();
  }
};

QTEST_MAIN(TestDevicesHapticBackends)
#include "test_devices_haptic_backends.moc"
