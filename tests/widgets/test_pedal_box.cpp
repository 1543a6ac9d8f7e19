// The Devices dock's joystick pedals, as the user works them: an unknown gamepad is listed as
// "not used" with its USB IDs; "Use as pedal" makes it a pedal; the axis' live bar follows the
// event stream; Capture rest and Capture full press calibrate it (an inverted axis here) and the
// box says why the pedal is not armed until it is seen at rest.
#include <fcntl.h>
#include <linux/joystick.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include "devices/DeviceMonitor.h"
#include "devices/DevicesModel.h"
#include "devices/PedalCalibrator.h"
#include "devices/PedalSettings.h"
#include "widgets/PedalBox.h"

using namespace fivrs;
using namespace fivrs::devices;

namespace {

bool writeFile(const QString& path, const QByteArray& text) {
  QDir().mkpath(QFileInfo(path).path());
  QFile f(path);
  return f.open(QIODevice::WriteOnly) && f.write(text) == text.size();
}

bool writeEvent(int fd, uint8_t type, uint8_t number, int16_t value) {
  js_event ev{};
  ev.type = type;
  ev.number = number;
  ev.value = value;
  return ::write(fd, &ev, sizeof(ev)) == static_cast<ssize_t>(sizeof(ev));
}

}  // namespace

class TestPedalBox : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(settingsDir_.isValid());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
    QCoreApplication::setOrganizationName(QStringLiteral("fivrs-test"));
    QCoreApplication::setApplicationName(QStringLiteral("pedal-box"));
  }

  void assignsAndCalibratesAGamepad() {
    QTemporaryDir dir, sysfs;
    const QString dev = sysfs.filePath(QStringLiteral("class/input/js0/device/"));
    QVERIFY(writeFile(dev + QStringLiteral("name"), "Logitech Gamepad F310\n"));
    QVERIFY(writeFile(dev + QStringLiteral("id/vendor"), "046d\n"));
    QVERIFY(writeFile(dev + QStringLiteral("id/product"), "c21d\n"));
    const QString node = dir.filePath(QStringLiteral("js0"));
    QCOMPARE(::mkfifo(node.toLocal8Bit().constData(), 0600), 0);
    const int writer = ::open(node.toLocal8Bit().constData(), O_RDWR);
    QVERIFY(writer >= 0);

    DeviceMonitorOptions o;
    o.hid = false;
    o.libusbHotplug = false;
    o.haptics = false;
    o.joystickDir = dir.path();
    o.sysfsRoot = sysfs.path();
    DeviceMonitor monitor(o);
    DevicesModel model;
    model.setRefreshInterval(0);
    connect(&monitor, &DeviceMonitor::deviceAdded, &model, &DevicesModel::addDevice);
    monitor.start();

    PedalBox box(&model);
    box.setMonitor(&monitor);
    box.show();
    QVERIFY(QTest::qWaitForWindowExposed(&box));
    QCOMPARE(box.unusedLabels().size(), qsizetype(1));
    QCOMPARE(box.unusedLabels().at(0)->text(), QStringLiteral("not used: joystick Logitech Gamepad F310 (046d:c21d)"));
    QCOMPARE(box.pedalChoice()->count(), 0);
    QVERIFY(!box.captureRestButton()->isEnabled());

    box.useButtons().at(0)->click();
    QCOMPARE(model.rowCount(), 1);
    QTRY_VERIFY(box.unusedLabels().isEmpty());
    QCOMPARE(box.pedalChoice()->count(), 1);
    auto* pedal = qobject_cast<JoystickPedal*>(model.device(0));
    QVERIFY(pedal);
    QCOMPARE(box.calibrator()->pedal(), pedal);
    QVERIFY(box.captureRestButton()->isEnabled());

    // Its left stick's vertical axis (1) rests high and goes low when pushed.
    QVERIFY(writeEvent(writer, JS_EVENT_AXIS | JS_EVENT_INIT, 0, 0));
    QVERIFY(writeEvent(writer, JS_EVENT_AXIS | JS_EVENT_INIT, 1, 31000));
    box.axisBox()->setValue(1);
    box.refreshLive();
    QCOMPARE(box.liveBar()->value(), 31000);
    box.captureRestButton()->click();
    QVERIFY(writeEvent(writer, JS_EVENT_AXIS, 1, -32000));
    box.refreshLive();
    QCOMPARE(box.liveBar()->value(), -32000);
    box.capturePressButton()->click();
    QCOMPARE(pedal->mapping().speedAxis, 1);
    QVERIFY(pedal->mapping().calibration.isInverted());
    // Still pushed: the new calibration has not seen it at rest.
    QVERIFY2(box.stateLabel()->text().contains(QLatin1String("Not armed")), qPrintable(box.stateLabel()->text()));
    QVERIFY(writeEvent(writer, JS_EVENT_AXIS, 1, 31000));
    box.refreshLive();
    QVERIFY2(!box.stateLabel()->text().contains(QLatin1String("Not armed")), qPrintable(box.stateLabel()->text()));
    QVERIFY2(box.stateLabel()->text().contains(QLatin1String("inverted")), qPrintable(box.stateLabel()->text()));
    QVERIFY(writeEvent(writer, JS_EVENT_AXIS, 1, -32000));
    box.refreshLive();
    QCOMPARE(pedal->input().pedal, 1.0);

    const std::unique_ptr<QSettings> shared = PedalSettings::openShared();
    PedalSettings saved(*shared);
    QVERIFY(saved.useAsPedal(QStringLiteral("046d-c21d")));
    const std::optional<PedalCalibration> c = saved.calibration(QStringLiteral("046d-c21d"));
    QVERIFY(c);
    QCOMPARE(c->axis, 1);
    QCOMPARE(c->range.rawReleased, 31000);
    QCOMPARE(c->range.rawPressed, -32000);

    // Stop using it: forgotten, gone from the table and the choice, listed as unused again.
    QVERIFY(box.stopUsingButton()->isEnabled());
    QPointer<JoystickPedal> gone(pedal);
    box.stopUsingButton()->click();
    QTRY_VERIFY(!gone);
    QCOMPARE(model.rowCount(), 0);
    QCOMPARE(box.pedalChoice()->count(), 0);
    QTRY_COMPARE(box.unusedLabels().size(), qsizetype(1));
    QVERIFY(!saved.useAsPedal(QStringLiteral("046d-c21d")));
    monitor.rescan();
    QCOMPARE(model.rowCount(), 0);
    monitor.stop();
    ::close(writer);
  }

 private:
  QTemporaryDir settingsDir_;
};

QTEST_MAIN(TestPedalBox)
#include "test_pedal_box.moc"
