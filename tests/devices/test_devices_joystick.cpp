// JoystickPedal: calibration, js_event reading from a socketpair and a FIFO, disconnects, the
// whole path from a pedal that is unplugged to the drill input the simulation reads, and the rule
// that an axis must be seen at rest before it can run the drill. PedalCalibrator: rest and full
// press captured from the event stream, inverted axes, saved per device.
#include <fcntl.h>
#include <linux/joystick.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "devices/DevicesModel.h"
#include "devices/InputMixer.h"
#include "devices/JoystickPedal.h"
#include "devices/PedalCalibrator.h"
#include "devices/PedalSettings.h"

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
    JoystickCalibration inverted{30000, -31000};  // reads high at rest
    QVERIFY(inverted.isInverted());
    QCOMPARE(joystickAxisToPedal(30000, inverted), 0.0);
    QCOMPARE(joystickAxisToPedal(32767, inverted), 0.0);  // beyond rest: clamped
    QCOMPARE(joystickAxisToPedal(-31000, inverted), 1.0);
    QCOMPARE(joystickAxisToPedal(-500, inverted), 0.5);
    JoystickCalibration half{0, 32767};  // a pedal that rests at 0
    QCOMPARE(joystickAxisToPedal(-1000, half), 0.0);
    QCOMPARE(joystickAxisToPedal(32767, half), 1.0);
    JoystickCalibration broken{5, 5};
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
    QVERIFY(writeEvent(writer, JS_EVENT_AXIS | JS_EVENT_INIT, 0, -32767));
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

  // The gamepad: its stick rests centred, which the default range reads as 50 %. It is
  // never seen at rest, so it never runs the drill, however long it is held or moved, and the mixer
  // and the dock's detail say why.
  void axisRestingAtHalfNeverStartsTheDrill() {
    SocketPair sp;
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    auto* pad = new JoystickPedal(sp.reader, QStringLiteral("Gamepad"), {}, &mixer);
    mixer.addDevice(pad);
    DevicesModel model;
    model.setRefreshInterval(0);
    model.addDevice(pad);
    // Read once before the stick reports: the mixer takes that "released" as a real reading and
    // arms, so only the pedal's own rule keeps the 50 % that follows from running the drill.
    mixer.tick(0.004);
    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS | JS_EVENT_INIT, 0, 0));
    for (int i = 0; i < 10; ++i) mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    QCOMPARE(pad->input().pedal, 0.0);
    QVERIFY(!pad->restSeen());
    QVERIFY2(pad->notArmedReason().contains(QLatin1String("50 %")), qPrintable(pad->notArmedReason()));
    QVERIFY2(mixer.statusMessage().contains(QLatin1String("not armed")), qPrintable(mixer.statusMessage()));
    const QString detail = model.data(model.index(0, DevicesModel::DetailColumn), Qt::DisplayRole).toString();
    QVERIFY2(detail.startsWith(QLatin1String("not armed")), qPrintable(detail));
    // Pushed all the way and back to the centre: still never at rest, never on.
    for (int16_t v : {16000, 32767, 8000, 0, 20000}) {
      QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS, 0, v));
      mixer.tick(0.004);
      QVERIFY(!out.read().drillOn);
      QCOMPARE(out.read().speed, 0.0);
    }
  }

  // A pedal whose first reading is pressed (foot down while it is plugged in) arms only after it
  // was released; the keyboard stays locked out meanwhile, as with any pedal.
  void firstReadingPressedArmsAfterRelease() {
    SocketPair sp;
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    auto* pedal = new JoystickPedal(sp.reader, QStringLiteral("Pedal"), {}, &mixer);
    mixer.addDevice(pedal);
    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS | JS_EVENT_INIT, 0, 32767));
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    QVERIFY(!pedal->notArmedReason().isEmpty());
    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS, 0, -32767));
    mixer.tick(0.004);
    QVERIFY(pedal->restSeen());
    QVERIFY(pedal->notArmedReason().isEmpty());
    QVERIFY(!out.read().drillOn);
    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS, 0, 32767));
    mixer.tick(0.004);
    QVERIFY(out.read().drillOn);
    QCOMPARE(out.read().speed, 1.0);
  }

  // Calibration from the event stream: an inverted pedal (high at rest) captured at rest and fully
  // pressed maps rest to 0 and press to 1, must be seen at rest under the new range, and is saved
  // for its device.
  void calibratorCapturesAnInvertedAxis() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("devices.ini")), QSettings::IniFormat);
    SocketPair sp;
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    JoystickMapping m;
    m.speedAxis = 0;
    auto* pedal = new JoystickPedal(sp.reader, QStringLiteral("Medical pedal"), m, &mixer);
    JoystickIdentity id;
    id.node = QStringLiteral("/dev/input/js3");
    id.vendorId = 0x1234;
    id.productId = 0xabcd;
    pedal->setIdentity(id);
    mixer.addDevice(pedal);
    PedalCalibrator calibrator(&settings);
    QSignalSpy applied(&calibrator, &PedalCalibrator::applied);
    QString error;
    QVERIFY(!calibrator.captureRest(&error));  // no pedal yet
    QVERIFY(!error.isEmpty());
    calibrator.setPedal(pedal);
    calibrator.setAxis(2);
    QVERIFY(!calibrator.captureRest(&error));  // axis 2 never reported
    QVERIFY2(error.contains(QLatin1String("Axis 2")), qPrintable(error));

    // The pedal at rest reads high on axis 2; the default range on axis 0 says nothing about it.
    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS | JS_EVENT_INIT, 0, 0));
    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS | JS_EVENT_INIT, 2, 29500));
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    QCOMPARE(calibrator.liveRaw(), 29500);
    QVERIFY(calibrator.captureRest(&error));
    // A "full press" captured without pressing is refused: too little travel.
    QVERIFY(calibrator.capturePress(&error));
    QCOMPARE(applied.count(), 0);
    QVERIFY2(calibrator.stateText().contains(QLatin1String("moved only 0")), qPrintable(calibrator.stateText()));
    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS, 2, -30500));
    mixer.tick(0.004);
    QVERIFY(calibrator.capturePress(&error));
    QCOMPARE(applied.count(), 1);
    QCOMPARE(pedal->mapping().speedAxis, 2);
    QVERIFY(pedal->mapping().calibration.isInverted());
    QVERIFY2(calibrator.stateText().contains(QLatin1String("inverted")), qPrintable(calibrator.stateText()));

    // Still pressed: the new range must see it at rest first.
    mixer.tick(0.004);
    QVERIFY(!out.read().drillOn);
    QCOMPARE(pedal->input().pedal, 0.0);
    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS, 2, 29500));
    mixer.tick(0.004);
    QCOMPARE(pedal->input().pedal, 0.0);
    QVERIFY(!out.read().drillOn);
    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS, 2, -500));  // half way
    mixer.tick(0.004);
    QVERIFY(std::abs(pedal->input().pedal - 0.5) < 1e-3);
    QVERIFY(out.read().drillOn);
    QVERIFY(writeEvent(sp.writer, JS_EVENT_AXIS, 2, -30500));
    mixer.tick(0.004);
    QCOMPARE(pedal->input().pedal, 1.0);
    QCOMPARE(out.read().speed, 1.0);

    const std::optional<PedalCalibration> saved = PedalSettings(settings).calibration(id.settingsKey(), &error);
    QVERIFY2(saved, qPrintable(error));
    QCOMPARE(id.settingsKey(), QStringLiteral("1234-abcd"));
    QCOMPARE(saved->axis, 2);
    QCOMPARE(saved->range.rawReleased, 29500);
    QCOMPARE(saved->range.rawPressed, -30500);
  }

  // A saved calibration that someone edited badly is not used, and the sentence says where it is.
  void wrongSavedCalibrationIsReported() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("devices.ini")), QSettings::IniFormat);
    PedalSettings saved(settings);
    settings.setValue(PedalSettings::calibrationKey(QStringLiteral("06a3-0763")),
                      QStringLiteral("{\"axis\": 0, \"rest\": 100, \"press\": 200}"));
    QString error;
    QVERIFY(!saved.calibration(QStringLiteral("06a3-0763"), &error));
    QVERIFY2(error.contains(QLatin1String("moved only 100")) && error.contains(settings.fileName()), qPrintable(error));
    settings.setValue(PedalSettings::calibrationKey(QStringLiteral("06a3-0763")), QStringLiteral("{\"axis\": -1}"));
    QVERIFY(!saved.calibration(QStringLiteral("06a3-0763"), &error));
    QVERIFY2(error.contains(QLatin1String("\"axis\"")), qPrintable(error));
    JoystickMapping m = saved.apply(QStringLiteral("06a3-0763"), {}, &error);
    QCOMPARE(m.speedAxis, 0);
    QVERIFY(m.calibration == JoystickCalibration{});
  }
};

QTEST_MAIN(TestDevicesJoystick)
#include "test_devices_joystick.moc"
