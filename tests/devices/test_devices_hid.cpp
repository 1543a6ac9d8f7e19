// HID report parsing (SpaceMouse, foot pedals) and the table of known devices, from byte arrays.
#include <QtTest>
#include <vector>

#include "devices/HidDeviceIds.h"
#include "devices/HidFootPedal.h"
#include "devices/HidReports.h"
#include "devices/SpaceMouse.h"

using namespace fivrs;
using namespace fivrs::devices;

namespace {

std::vector<uint8_t> report(uint8_t id, std::initializer_list<int> values) {
  std::vector<uint8_t> r{id};
  for (int v : values) {
    const auto u = static_cast<uint16_t>(static_cast<int16_t>(v));
    r.push_back(static_cast<uint8_t>(u & 0xff));
    r.push_back(static_cast<uint8_t>(u >> 8));
  }
  return r;
}

}  // namespace

class TestDevicesHid : public QObject {
  Q_OBJECT
 private slots:
  void spaceMouseTranslationAndRotationReports() {
    SpaceMouseRaw raw;
    auto t = report(1, {100, -200, 350});
    QCOMPARE(parseSpaceMouseReport(t.data(), t.size(), raw), int(kSpaceMouseTranslation));
    QCOMPARE(raw.axes[0], 100);
    QCOMPARE(raw.axes[1], -200);
    QCOMPARE(raw.axes[2], 350);
    auto r = report(2, {-1, 2, -350});
    QCOMPARE(parseSpaceMouseReport(r.data(), r.size(), raw), int(kSpaceMouseRotation));
    QCOMPARE(raw.axes[3], -1);
    QCOMPARE(raw.axes[5], -350);
    QCOMPARE(raw.axes[0], 100);  // translation kept
  }

  void spaceMouseCombinedReportOfNewerModels() {
    SpaceMouseRaw raw;
    auto t = report(1, {1, 2, 3, -4, -5, -6});
    QCOMPARE(t.size(), std::size_t(13));
    QCOMPARE(parseSpaceMouseReport(t.data(), t.size(), raw), int(kSpaceMouseTranslation | kSpaceMouseRotation));
    QCOMPARE(raw.axes, (std::array<int, 6>{1, 2, 3, -4, -5, -6}));
  }

  void spaceMouseButtonsAndOddReports() {
    SpaceMouseRaw raw;
    const uint8_t b[] = {3, 0x03, 0x00, 0x80};
    QCOMPARE(parseSpaceMouseReport(b, sizeof(b), raw), int(kSpaceMouseButtons));
    QCOMPARE(raw.buttons, uint32_t(0x800003));
    const uint8_t shortReport[] = {1, 0x10, 0x00};
    QCOMPARE(parseSpaceMouseReport(shortReport, sizeof(shortReport), raw), int(kSpaceMouseNone));
    const uint8_t battery[] = {0x17, 100};
    QCOMPARE(parseSpaceMouseReport(battery, sizeof(battery), raw), int(kSpaceMouseNone));
    QCOMPARE(parseSpaceMouseReport(nullptr, 0, raw), int(kSpaceMouseNone));
    QCOMPARE(raw.buttons, uint32_t(0x800003));
  }

  void spaceMouseScalingDeadZoneAndFrame() {
    SpaceMouseScaling s;
    s.fullScale = 350;
    s.deadZone = 0.1;
    s.maxTranslationMmPerS = 20;
    s.maxRotationRadPerS = 1.0;
    SpaceMouseRaw raw;
    Vec3 t, r;
    raw.axes = {30, -30, 34, 0, 0, 0};  // all inside the dead zone (35)
    spaceMouseToMotion(raw, s, t, r);
    QCOMPARE(t, (Vec3{0, 0, 0}));
    // Full push right, pull towards the user, press down.
    raw.axes = {350, 350, 350, 0, 0, 0};
    spaceMouseToMotion(raw, s, t, r);
    QCOMPARE(t, (Vec3{20, -20, 20}));  // right, down (-y), towards the viewer (+z)
    raw.axes = {700, 0, 0, 0, 0, 0};  // beyond full scale: clamped
    spaceMouseToMotion(raw, s, t, r);
    QCOMPARE(t[0], 20.0);
    // Just past the dead zone the output starts near 0, not at the dead zone's value.
    raw.axes = {36, 0, 0, 0, 0, 0};
    spaceMouseToMotion(raw, s, t, r);
    QVERIFY(t[0] > 0 && t[0] < 0.1);
    raw.axes = {0, 0, 0, 350, 0, -350};
    spaceMouseToMotion(raw, s, t, r);
    QCOMPARE(r, (Vec3{1, 1, 0}));
    s.sign = {1, 1, 1, -1, 1, 1};
    spaceMouseToMotion(raw, s, t, r);
    QCOMPARE(r[0], -1.0);
  }

  void keyboardStylePedalReports() {
    const uint8_t up[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    const uint8_t key[8] = {0, 0, 0x05, 0, 0, 0, 0, 0};
    const uint8_t modifier[8] = {0x02, 0, 0, 0, 0, 0, 0, 0};
    const uint8_t reserved[8] = {0, 0xff, 0, 0, 0, 0, 0, 0};  // the reserved byte is not a key
    const uint8_t withId[9] = {1, 0, 0, 0x04, 0, 0, 0, 0, 0};
    const uint8_t withIdUp[9] = {1, 0, 0, 0, 0, 0, 0, 0, 0};
    const uint8_t mouse[4] = {0x01, 0, 0, 0};
    auto f = PedalReportFormat::KeyboardSwitch;
    QCOMPARE(parsePedalReport(f, up, 8), 0u);
    QCOMPARE(parsePedalReport(f, key, 8), 1u);
    QCOMPARE(parsePedalReport(f, modifier, 8), 1u);
    QCOMPARE(parsePedalReport(f, reserved, 8), 0u);
    QCOMPARE(parsePedalReport(f, withId, 9), 1u);
    QCOMPARE(parsePedalReport(f, withIdUp, 9), 0u);
    QCOMPARE(parsePedalReport(f, mouse, 4), 1u);
    QCOMPARE(parsePedalReport(f, nullptr, 0), 0u);
  }

  void infinityPedalReports() {
    const uint8_t middle[2] = {0x02, 0x00};
    const uint8_t all[2] = {0x07, 0x00};
    const uint8_t noise[2] = {0xf8, 0xff};
    auto f = PedalReportFormat::InfinityBitmask;
    QCOMPARE(parsePedalReport(f, middle, 2), 2u);
    QCOMPARE(parsePedalReport(f, all, 2), 7u);
    QCOMPARE(parsePedalReport(f, noise, 2), 0u);
    QCOMPARE(parsePedalReport(f, middle, 1), 2u);
    const PedalButtonMap m = defaultPedalButtons(f);
    QCOMPARE(m.drillMask, 2u);
    QCOMPARE(m.clutchMask, 1u);
    QCOMPARE(m.burrNextMask, 4u);
  }

  void knownDevices() {
    auto nav = findKnownHidDevice(0x046d, 0xc626, {}, 0);
    QVERIFY(nav && nav->kind == DeviceKind::SpaceMouse);
    QVERIFY(!findKnownHidDevice(0x046d, 0xc077, {}, 0));  // a Logitech mouse
    QVERIFY(findKnownHidDevice(0x256f, 0xc635, {0x01, 0x08}, 0));  // SpaceMouse Compact
    QVERIFY(findKnownHidDevice(0x256f, 0xc635, {}, 0));            // usage unknown: take it
    QVERIFY(!findKnownHidDevice(0x256f, 0xc651, {0x01, 0x02}, 0));  // a CadMouse interface
    auto pcs = findKnownHidDevice(0x0c45, 0x7403, {0x01, 0x06}, 0);
    QVERIFY(pcs && pcs->kind == DeviceKind::FootPedal && pcs->pedalFormat == PedalReportFormat::KeyboardSwitch);
    QVERIFY(!findKnownHidDevice(0x0c45, 0x7403, {0x01, 0x02}, 1));  // its mouse interface
    QVERIFY(!findKnownHidDevice(0x3553, 0xb001, {}, 1));
    QVERIFY(findKnownHidDevice(0x3553, 0xb001, {}, 0));
    QVERIFY(findKnownHidDevice(0x1a86, 0xe026, {0x01, 0x06}, 0));
    auto inf = findKnownHidDevice(0x05f3, 0x00ff, {0x0c, 0x03}, 0);
    QVERIFY(inf && inf->pedalFormat == PedalReportFormat::InfinityBitmask);
    QVERIFY(!findKnownHidDevice(0x1234, 0x5678, {}, 0));
  }

  void unopenableDevicesReportAnError() {
    HidDeviceInfo info;
    info.path = QStringLiteral("/nonexistent/hidraw99");
    info.vendorId = 0x256f;
    info.productId = 0xc635;
    SpaceMouse mouse(info, QStringLiteral("SpaceMouse Compact"));
    QCOMPARE(mouse.connectionState(), ConnectionState::Error);
    QVERIFY(!mouse.statusMessage().isEmpty());
    mouse.poll();
    mouse.setMode(MotionTarget::Camera);
    QCOMPARE(mouse.mode(), MotionTarget::Camera);
    QCOMPARE(mouse.id(), QStringLiteral("hid:256f:c635:/nonexistent/hidraw99"));
    HidFootPedal pedal(info, PedalReportFormat::KeyboardSwitch, QStringLiteral("pedal"));
    QCOMPARE(pedal.connectionState(), ConnectionState::Error);
    pedal.poll();
    QVERIFY(!pedal.reconnect(QStringLiteral("/nonexistent/hidraw98")));
    pedal.markDisconnected(QStringLiteral("unplugged"));
    QCOMPARE(pedal.connectionState(), ConnectionState::Disconnected);
  }
};

QTEST_MAIN(TestDevicesHid)
#include "test_devices_hid.moc"
