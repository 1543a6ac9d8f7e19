// JoystickPedal: calibration, js_event reading from a socketpair and a FIFO, disconnects, and the
// whole path from a pedal that is unplugged to the drill input the simulation reads.
#include <fcntl.h>
#include <linux/joystick.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "devices/InputMixer.h"
#include "devices/JoystickPedal.h"

using namespace fivrs;
using namespace fivrs::devices;

namespace {

bool writeEvent(int fd, uint8_t type, uint8_t number, int16_t value) {
  js_event ev{};
  ev.time = 1;
  ev.type = type;
  ev.number = number;
  ev.value = value;
  return ::write(fd, &ev, sizeof(ev)) == static_cast<ssize_t>(sizeof(ev));
}

struct SocketPair {
  int reader = -1, writer = -1;
  SocketPair() {
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM, 0, fds) == 0) {
      reader = fds[0];
      writer = fds[1];
    }
  }
  ~SocketPair() { closeWriter(); }
  void closeWriter() {
    if (writer >= 0) ::close(writer);
    writer = -1;
  }
};

}  // namespace

class TestDevicesJoystick : public QObject {
  Q_OBJECT
 private slots:
  void calibrationMapsTheAxis() {
    JoystickCalibration c;
    QCOMPARE(joystickAxisToPedal(-32767, c), 0.0);
    QCOMPARE(joystickAxisToPedal(32767, c), 1.0);
    QCOMPARE(joystickAxisToPedal(0, c), 0.5);
    QCOMPARE(joystickAxisToPedal(-32768, c), 0.0);  // clamped
    c.invert = true;
    QCOMPARE(joystickAxisToPedal(-32767, c), 1.0);
    QCOMPARE(joystickAxisToPedal(32767, c), 0.0);
    JoystickCalibration half{0, 32767, false};  // a pedal that rests at 0
    QCOMPARE(joystickAxisToPedal(-1000, half), 0.0);
    QCOMPARE(joystickAxisToPedal(32767, half), 1.0);
    JoystickCalibration broken{5, 5, false};
    QCOMPARE(joystickAxisToPedal(100, broken), 0.0);
  }

  void readsEventsAndNoticesTheUnplug() {
    SocketPair sp;
    QVERIFY(sp.reader >= 0);
    JoystickPedal pedal(sp.reader, QStringLiteral("Test pedal"));
    QVERIFY(pedal.isConnected());
    QSignalSpy actions(&pedal, &InputDevice::actionRequested);
    QSignalSpy connection(&pedal, &InputDevice::connectionChanged);
    pedal.poll();  // nothing there: must not block
    QCOMPARE(pedal.input().pedal, 0.0);

    // The driver's initial state: a button already down is a level, not a press.
    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS | JS_EVENT_INIT, 0, -32767));
    QVERIFY(writeEvent(sp.writer, JS_EVENT_BUTTON | JS_EVENT_INIT, 1, 1));
    pedal.poll();
    QCOMPARE(pedal.input().pedal, 0.0);
    QCOMPARE(actions.count(), 0);

    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS, 0, 32767));
    QVERIFY(writeEvent(sp.writer, JS_EVENT_BUTTON, 0, 1));  // clutch
    QVERIFY(writeEvent(sp.writer, JS_EVENT_BUTTON, 1, 0));
    QVERIFY(writeEvent(sp.writer, JS_EVENT_BUTTON, 1, 1));  // next burr
    QVERIFY(writeEvent(sp.writer, JS_EVENT_BUTTON, 2, 1));  // previous burr
    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS, 3, 1234));  // another axis: ignored
    pedal.poll();
    QCOMPARE(pedal.input().pedal, 1.0);
    QVERIFY(pedal.input().clutch);
    QCOMPARE(pedal.rawAxis(), 32767);
    QCOMPARE(actions.count(), 2);
    QCOMPARE(actions.at(0).at(0).value<DeviceAction>(), DeviceAction::BurrNext);
    QCOMPARE(actions.at(1).at(0).value<DeviceAction>(), DeviceAction::BurrPrevious);

    // Half an event, then the rest: still one event.
    js_event ev{};
    ev.type = JS_EVENT_AXIS;
    ev.number = 0;
    ev.value = 0;
    const char* bytes = reinterpret_cast<const char*>(&ev);
    QCOMPARE(::write(sp.writer, bytes, 3), ssize_t(3));
    pedal.poll();
    QCOMPARE(pedal.input().pedal, 1.0);
    QCOMPARE(::write(sp.writer, bytes + 3, sizeof(ev) - 3), ssize_t(sizeof(ev) - 3));
    pedal.poll();
    QCOMPARE(pedal.input().pedal, 0.5);

    sp.closeWriter();
    pedal.poll();
    QCOMPARE(pedal.connectionState(), ConnectionState::Disconnected);
    QCOMPARE(connection.count(), 1);
    QCOMPARE(pedal.input().pedal, 0.0);  // no stale depth
    QVERIFY(!pedal.input().clutch);
    pedal.poll();  // closed: harmless
  }

  void switchButtonPedal() {
    SocketPair sp;
    JoystickMapping m;
    m.speedAxis = -1;
    m.switchButton = 4;
    JoystickPedal pedal(sp.reader, QStringLiteral("switch"), m);
    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS, 0, 32767));  // no axis mapped
    pedal.poll();
    QCOMPARE(pedal.input().pedal, 0.0);
    QVERIFY(writeEvent(sp.writer, JS_EVENT_BUTTON, 4, 1));
    pedal.poll();
    QCOMPARE(pedal.input().pedal, 1.0);
  }

  void fifoByPathAndReconnect() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("js0"));
    QCOMPARE(::mkfifo(path.toLocal8Bit().constData(), 0600), 0);
    // O_RDWR never blocks on a FIFO and keeps a writer present while the pedal opens.
    int writer = ::open(path.toLocal8Bit().constData(), O_RDWR);
    QVERIFY(writer >= 0);
    JoystickPedal pedal(path);
    QVERIFY(pedal.isConnected());
    QCOMPARE(pedal.path(), path);
    QVERIFY(pedal.driverName().isEmpty());
    QVERIFY(writeEvent(writer, JS_EVENT_AXIS, 0, 32767));
    pedal.poll();
    QCOMPARE(pedal.input().pedal, 1.0);
    ::close(writer);
    pedal.poll();
    QCOMPARE(pedal.connectionState(), ConnectionState::Disconnected);

    writer = ::open(path.toLocal8Bit().constData(), O_RDWR);
    QVERIFY(pedal.reconnect(path));
    QVERIFY(pedal.isConnected());
    QCOMPARE(pedal.input().pedal, 0.0);  // until the axis reports again
    ::close(writer);
  }

  void missingNodeIsAnErrorNotACrash() {
    JoystickPedal pedal(QStringLiteral("/nonexistent/js9"));
    QCOMPARE(pedal.connectionState(), ConnectionState::Error);
    QVERIFY(!pedal.statusMessage().isEmpty());
    pedal.poll();
    QVERIFY(!pedal.reconnect(QString()));
  }

  // The test, end to end: an unplugged joystick pedal stops the drill in the tick that
  // reads the unplug.
  void pedalDisconnectStopsTheDrill() {
    SocketPair sp;
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    auto* pedal = new JoystickPedal(sp.reader, QStringLiteral("FIVRS pedal"), {}, &mixer);
    mixer.addDevice(pedal);
    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS | JS_EVENT_INIT, 0, -32767));
    mixer.tick(0.001);
    QVERIFY(!out.read().drillOn);
    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS, 0, 16384));
    mixer.tick(0.001);
    QVERIFY(out.read().drillOn);
    QVERIFY(std::abs(out.read().speed - 0.75) < 1e-3);

    sp.closeWriter();
    mixer.tick(0.001);
    const sim::DrillInput in = out.read();
    QVERIFY(!in.drillOn);
    QVERIFY(!in.commandDeviceConnected);
    QCOMPARE(in.speed, 0.0);
    QVERIFY(mixer.statusMessage().contains(QLatin1String("FIVRS pedal")));
  }
};

QTEST_MAIN(TestDevicesJoystick)
#include "test_devices_joystick.moc"
