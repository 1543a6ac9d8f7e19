// DeviceMonitor: starts and stops cleanly with no USB at all (this machine and CI), and finds a
// joystick pedal that appears in (and leaves) a watched directory.
#include <fcntl.h>
#include <linux/joystick.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "devices/DeviceMonitor.h"

using namespace fivrs::devices;

class TestDevicesMonitor : public QObject {
  Q_OBJECT
 private slots:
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
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("js0"));
    QCOMPARE(::mkfifo(path.toLocal8Bit().constData(), 0600), 0);
    const int writer = ::open(path.toLocal8Bit().constData(), O_RDWR);
    QVERIFY(writer >= 0);
    DeviceMonitorOptions o;
    o.hid = false;
    o.libusbHotplug = false;
    o.joystickDir = dir.path();
    o.pollIntervalMs = 50;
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
    ::close(writer);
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
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("js0"));
    DeviceMonitorOptions o;
    o.hid = false;
    o.libusbHotplug = false;
    o.joystickDir = dir.path();
    o.pollIntervalMs = 50;
    DeviceMonitor monitor(o);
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

  void joystickNameFilterSkipsOtherJoysticks() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("js1"));
    QCOMPARE(::mkfifo(path.toLocal8Bit().constData(), 0600), 0);
    const int writer = ::open(path.toLocal8Bit().constData(), O_RDWR);
    DeviceMonitorOptions o;
    o.hid = false;
    o.libusbHotplug = false;
    o.joystickDir = dir.path();
    o.joystickNameFilter = {QStringLiteral("pedal")};  // a FIFO has no joystick name
    DeviceMonitor monitor(o);
    QSignalSpy added(&monitor, &DeviceMonitor::deviceAdded);
    monitor.start();
    monitor.rescan();
    QCOMPARE(added.count(), 0);
    monitor.stop();
    ::close(writer);
  }
};

QTEST_MAIN(TestDevicesMonitor)
#include "test_devices_monitor.moc"
