// DeviceMonitor: starts and stops cleanly with no USB at all (this machine and CI), finds a
// joystick pedal that appears in (and leaves) a watched directory, and takes a joystick as a pedal
// only by its USB IDs (a fake sysfs in a temporary folder) or the user's "Use as pedal", which
// survives a restart with the calibration (QSettings in a temporary folder).
#include <fcntl.h>
#include <linux/joystick.h>
#include <sys/stat.h>
#include <unistd.h>

#include <memory>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "devices/DeviceMonitor.h"
#include "devices/InputMixer.h"
#include "devices/PedalCalibrator.h"
#include "devices/PedalSettings.h"

using namespace fivrs;
using namespace fivrs::devices;

namespace {

bool writeFile(const QString& path, const QByteArray& text) {
  QDir().mkpath(QFileInfo(path).path());
  QFile f(path);
  return f.open(QIODevice::WriteOnly) && f.write(text) == text.size();
}

// What the kernel publishes for /dev/input/<node>: sysfs/class/input/<node>/device/{name,id/...}.
bool fakeSysfs(const QString& sysfs, const QString& node, const QByteArray& name, const QByteArray& vendor,
               const QByteArray& product) {
  const QString dev = QStringLiteral("%1/class/input/%2/device/").arg(sysfs, node);
  return writeFile(dev + QStringLiteral("name"), name + '\n') && writeFile(dev + QStringLiteral("id/vendor"), vendor + '\n') &&
         writeFile(dev + QStringLiteral("id/product"), product + '\n');
}

bool writeEvent(int fd, uint8_t type, uint8_t number, int16_t value) {
  js_event ev{};
  ev.type = type;
  ev.number = number;
  ev.value = value;
  return ::write(fd, &ev, sizeof(ev)) == static_cast<ssize_t>(sizeof(ev));
}

// A joystick node (a FIFO the test writes js_events into) with its sysfs entry.
struct FakeJoystick {
  QString path;
  int writer = -1;
  FakeJoystick(const QString& dir, const QString& sysfs, const QString& node, const QByteArray& name,
               const QByteArray& vendor, const QByteArray& product)
      : path(dir + QLatin1Char('/') + node) {
    if (!fakeSysfs(sysfs, node, name, vendor, product)) return;
    if (::mkfifo(path.toLocal8Bit().constData(), 0600) != 0) return;
    // O_RDWR never blocks on a FIFO and keeps a writer present while the pedal opens.
    writer = ::open(path.toLocal8Bit().constData(), O_RDWR);
  }
  ~FakeJoystick() {
    if (writer >= 0) ::close(writer);
  }
};

DeviceMonitorOptions joystickOptions(const QTemporaryDir& dir, const QString& sysfs) {
  DeviceMonitorOptions o;
  o.hid = false;
  o.libusbHotplug = false;
  o.haptics = false;
  o.joystickDir = dir.path();
  o.sysfsRoot = sysfs;
  o.pollIntervalMs = 50;
  return o;
}

}  // namespace

class TestDevicesMonitor : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(settingsDir_.isValid());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
    QCoreApplication::setOrganizationName(QStringLiteral("fivrs-test"));
    QCoreApplication::setApplicationName(QStringLiteral("devices-monitor"));
  }

  void startsAndStopsWithNoDevices() {
    QTemporaryDir empty;
    DeviceMonitorOptions o;
    o.joystickDir = empty.path();
    o.pollIntervalMs = 200;
    DeviceMonitor monitor(o);
    QSignalSpy backend(&monitor, &DeviceMonitor::backendChanged);
    QElapsedTimer clock;
    clock.start();
    monitor.start();
    QVERIFY(monitor.isRunning());
    QCOMPARE(backend.count(), 1);
    QVERIFY(!monitor.backendDescription().isEmpty());
    qInfo("backend: %s", qPrintable(monitor.backendDescription()));
    monitor.rescan();  // a few enumerations, now rather than after a sleep
    monitor.rescan();
    // A developer machine may have a real SpaceMouse or pedal; each must be in a sane state.
    for (InputDevice* d : monitor.devices()) QVERIFY(!d->id().isEmpty());
    monitor.stop();
    QVERIFY(!monitor.isRunning());
    QVERIFY(!monitor.hotplugActive());
    QVERIFY2(clock.elapsed() < 3000, "start/stop must not hang");
    monitor.stop();  // twice: harmless
  }

  // start() twice adopts a device once; stop and start again keep it; destroying the monitor
  // while it runs with a device open is clean (ASan checks the teardown).
  void restartAndDestroyWhileRunning() {
    QTemporaryDir dir, sysfs;
    FakeJoystick js(dir.path(), sysfs.path(), QStringLiteral("js0"), "CH PRO PEDALS USB", "068e", "00f2");
    QVERIFY(js.writer >= 0);
    const DeviceMonitorOptions o = joystickOptions(dir, sysfs.path());
    for (int i = 0; i < 3; ++i) {
      DeviceMonitor monitor(o);
      QSignalSpy added(&monitor, &DeviceMonitor::deviceAdded);
      monitor.start();
      monitor.start();  // idempotent
      QVERIFY(monitor.isRunning());
      QTRY_COMPARE(monitor.devices().size(), qsizetype(1));
      QVERIFY(monitor.devices().at(0)->isConnected());
      monitor.stop();
      QVERIFY(!monitor.isRunning());
      monitor.start();
      QVERIFY(monitor.isRunning());
      monitor.rescan();  // two more enumerations: the same node is not adopted again
      monitor.rescan();
      QCOMPARE(monitor.devices().size(), qsizetype(1));
      QCOMPARE(added.count(), 1);
    }  // destroyed running
  }

  void missingHotplugFallsBackToPolling() {
    DeviceMonitorOptions o;
    o.libusbHotplug = false;
    o.hid = false;
    o.joystickDir = QStringLiteral("/nonexistent/input");
    DeviceMonitor monitor(o);
    monitor.start();
    QVERIFY(!monitor.hotplugActive());
    QVERIFY(monitor.backendDescription().startsWith(QLatin1String("polling")));
  }

  void joystickArrivesAndLeaves() {
    QTemporaryDir dir, sysfs;
    const QString path = dir.filePath(QStringLiteral("js0"));
    QVERIFY(fakeSysfs(sysfs.path(), QStringLiteral("js0"), "Saitek Pro Flight Rudder Pedals", "06a3", "0763"));
    DeviceMonitor monitor(joystickOptions(dir, sysfs.path()));
    QSignalSpy added(&monitor, &DeviceMonitor::deviceAdded);
    monitor.start();
    QCOMPARE(added.count(), 0);

    QCOMPARE(::mkfifo(path.toLocal8Bit().constData(), 0600), 0);
    int writer = ::open(path.toLocal8Bit().constData(), O_RDWR);
    QVERIFY(writer >= 0);
    QTRY_COMPARE(added.count(), 1);
    auto* pedal = qobject_cast<JoystickPedal*>(added.at(0).at(0).value<InputDevice*>());
    QVERIFY(pedal);
    QVERIFY(pedal->isConnected());
    QCOMPARE(pedal->kind(), DeviceKind::FootPedal);
    QCOMPARE(monitor.devices().size(), qsizetype(1));

    // The node goes away (unplugged): the monitor marks it even before anyone reads.
    QCOMPARE(::unlink(path.toLocal8Bit().constData()), 0);
    QTRY_COMPARE(pedal->connectionState(), ConnectionState::Disconnected);
    ::close(writer);

    // It comes back under the same node: the same device object is reopened, not a new one.
    QCOMPARE(::mkfifo(path.toLocal8Bit().constData(), 0600), 0);
    writer = ::open(path.toLocal8Bit().constData(), O_RDWR);
    QTRY_VERIFY(pedal->isConnected());
    QCOMPARE(added.count(), 1);
    monitor.stop();
    ::close(writer);
  }

  // A known pedal's USB IDs: adopted, named as sysfs names it, with the known speed axis; its
  // axis at rest and pressed reaches the mixer.
  void knownPedalIdIsAdopted() {
    QTemporaryDir dir, sysfs;
    FakeJoystick js(dir.path(), sysfs.path(), QStringLiteral("js2"), "Thrustmaster T.Flight Rudder Pedals", "044f", "b679");
    QVERIFY(js.writer >= 0);
    DeviceMonitor monitor(joystickOptions(dir, sysfs.path()));
    QSignalSpy added(&monitor, &DeviceMonitor::deviceAdded);
    monitor.start();
    QCOMPARE(added.count(), 1);
    QVERIFY(monitor.unusedJoysticks().isEmpty());
    auto* pedal = qobject_cast<JoystickPedal*>(added.at(0).at(0).value<InputDevice*>());
    QVERIFY(pedal);
    QCOMPARE(pedal->identity().usbIdText(), QStringLiteral("044f:b679"));
    QVERIFY2(pedal->displayName().contains(QLatin1String("Thrustmaster")), qPrintable(pedal->displayName()));
    QCOMPARE(pedal->mapping().speedAxis, 0);
    QVERIFY(!DeviceMonitor::isAssigned(*pedal));
    QString error;
    QVERIFY(!monitor.stopUsingAsPedal(pedal, &error));  // a known pedal is always one
    QVERIFY2(error.contains(QLatin1String("044f:b679")), qPrintable(error));
    QVERIFY(pedal->isConnected());

    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    mixer.addDevice(pedal);
    QVERIFY(writeEvent(js.writer, JS_EVENT_AXIS | JS_EVENT_INIT, 0, -32767));
    QVERIFY(writeEvent(js.writer, JS_EVENT_AXIS | JS_EVENT_INIT, 2, 0));  // the rudder, centred
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    QVERIFY(writeEvent(js.writer, JS_EVENT_AXIS, 0, 32767));
    mixer.tick(0.004);
    QVERIFY(out.read().drillOn);
    monitor.stop();
  }

  // An unknown gamepad is listed, never opened, never a pedal, until the user assigns it; the
  // assignment and the calibration made afterwards hold for a new monitor (a restart), which adopts
  // it at once with that calibration.
  void unknownGamepadIsIgnoredUntilAssigned() {
    QTemporaryDir dir, sysfs;
    FakeJoystick pad(dir.path(), sysfs.path(), QStringLiteral("js0"), "Microsoft X-Box 360 pad", "045e", "028e");
    FakeJoystick mouse(dir.path(), sysfs.path(), QStringLiteral("js1"), "3Dconnexion SpaceMouse Compact", "256f", "c635");
    QVERIFY(pad.writer >= 0 && mouse.writer >= 0);
    const DeviceMonitorOptions o = joystickOptions(dir, sysfs.path());
    {
      DeviceMonitor monitor(o);
      QSignalSpy added(&monitor, &DeviceMonitor::deviceAdded);
      QSignalSpy unused(&monitor, &DeviceMonitor::unusedJoysticksChanged);
      monitor.start();
      monitor.rescan();
      QCOMPARE(added.count(), 0);
      QCOMPARE(unused.count(), 1);  // once: a rescan that finds the same joysticks says nothing
      const QList<JoystickIdentity> list = monitor.unusedJoysticks();
      QCOMPARE(list.size(), qsizetype(2));
      QCOMPARE(list.at(0).node, pad.path);
      QCOMPARE(list.at(0).describe(), QStringLiteral("Microsoft X-Box 360 pad (045e:028e)"));
      QCOMPARE(list.at(1).usbIdText(), QStringLiteral("256f:c635"));

      QString error;
      QVERIFY(!monitor.useJoystickAsPedal(dir.filePath(QStringLiteral("js9")), &error));
      QVERIFY2(error.contains(QLatin1String("js9")), qPrintable(error));
      QVERIFY2(monitor.useJoystickAsPedal(pad.path, &error), qPrintable(error));
      QCOMPARE(added.count(), 1);
      QCOMPARE(monitor.unusedJoysticks().size(), qsizetype(1));
      auto* pedal = qobject_cast<JoystickPedal*>(added.at(0).at(0).value<InputDevice*>());
      QVERIFY(pedal && pedal->isConnected());
      QCOMPARE(pedal->path(), pad.path);
      monitor.rescan();
      QCOMPARE(added.count(), 1);

      // Calibrated on its trigger (axis 5: -32767 released, 32767 pulled); saved in the shared settings.
      QVERIFY(writeEvent(pad.writer, JS_EVENT_AXIS | JS_EVENT_INIT, 0, 0));
      QVERIFY(writeEvent(pad.writer, JS_EVENT_AXIS | JS_EVENT_INIT, 5, -32767));
      pedal->poll();
      PedalCalibrator calibrator;
      calibrator.setPedal(pedal);
      calibrator.setAxis(5);
      QVERIFY(calibrator.captureRest(&error));
      QVERIFY(writeEvent(pad.writer, JS_EVENT_AXIS, 5, 32767));
      pedal->poll();
      QVERIFY(calibrator.capturePress(&error));
      QCOMPARE(pedal->mapping().speedAxis, 5);
    }
    // The settings sit in the organisation's Devices file, which fivrs-session reads too.
    const std::unique_ptr<QSettings> shared = PedalSettings::openShared();
    QVERIFY2(shared->fileName().startsWith(settingsDir_.path()), qPrintable(shared->fileName()));
    QVERIFY(PedalSettings(*shared).useAsPedal(QStringLiteral("045e-028e")));

    DeviceMonitor restarted(o);
    QSignalSpy added(&restarted, &DeviceMonitor::deviceAdded);
    restarted.start();
    QCOMPARE(added.count(), 1);
    auto* pedal = qobject_cast<JoystickPedal*>(added.at(0).at(0).value<InputDevice*>());
    QVERIFY(pedal);
    QCOMPARE(pedal->mapping().speedAxis, 5);
    QCOMPARE(pedal->mapping().calibration.rawReleased, -32767);
    QCOMPARE(pedal->mapping().calibration.rawPressed, 32767);
    QCOMPARE(restarted.unusedJoysticks().size(), qsizetype(1));  // the SpaceMouse stays unused
    restarted.stop();
    PedalSettings(*shared).setUseAsPedal(QStringLiteral("045e-028e"), false);
  }

  // A gamepad plugged in under the node a pedal left is not taken for that pedal.
  void anotherJoystickUnderAPedalsNodeIsNotThePedal() {
    QTemporaryDir dir, sysfs;
    DeviceMonitor monitor(joystickOptions(dir, sysfs.path()));
    QSignalSpy added(&monitor, &DeviceMonitor::deviceAdded);
    auto pedalJs = std::make_unique<FakeJoystick>(dir.path(), sysfs.path(), QStringLiteral("js0"),
                                                  "Saitek Pro Flight Rudder Pedals", "06a3", "0763");
    QVERIFY(pedalJs->writer >= 0);
    monitor.start();
    QCOMPARE(added.count(), 1);
    auto* pedal = qobject_cast<JoystickPedal*>(added.at(0).at(0).value<InputDevice*>());
    QVERIFY(::unlink(pedalJs->path.toLocal8Bit().constData()) == 0);
    pedalJs.reset();
    monitor.rescan();
    QCOMPARE(pedal->connectionState(), ConnectionState::Disconnected);
    FakeJoystick pad(dir.path(), sysfs.path(), QStringLiteral("js0"), "Microsoft X-Box 360 pad", "045e", "028e");
    QVERIFY(pad.writer >= 0);
    monitor.rescan();
    QCOMPARE(pedal->connectionState(), ConnectionState::Disconnected);
    QCOMPARE(monitor.unusedJoysticks().size(), qsizetype(1));
    QCOMPARE(added.count(), 1);
    monitor.stop();
  }

 private:
  QTemporaryDir settingsDir_;
};

QTEST_MAIN(TestDevicesMonitor)
#include "test_devices_monitor.moc"
