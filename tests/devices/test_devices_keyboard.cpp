// KeyboardMouseDevice: the bindings, sent as real QKeyEvents through the event filter.
#include <QKeyEvent>
#include <QSignalSpy>
#include <QWheelEvent>
#include <QtTest>

#include "devices/InputMixer.h"
#include "devices/KeyboardMouseDevice.h"

using namespace fivrs;
using namespace fivrs::devices;

namespace {

struct Target : QObject {
  bool reached = false;
  bool event(QEvent* e) override {
    if (e->type() == QEvent::KeyPress || e->type() == QEvent::KeyRelease || e->type() == QEvent::ShortcutOverride)
      reached = true;
    return QObject::event(e);
  }
};

// Sends a key event to `target` (the filter sees it first); returns whether the filter consumed it.
bool key(Target* target, QEvent::Type type, int k, Qt::KeyboardModifiers mods = Qt::NoModifier,
         bool autoRepeat = false) {
  QKeyEvent ev(type, k, mods, QString(), autoRepeat);
  target->reached = false;
  QCoreApplication::sendEvent(target, &ev);
  return !target->reached;
}

}  // namespace

class TestDevicesKeyboard : public QObject {
  Q_OBJECT
 private slots:
  void movementKeysAreHeldVelocities() {
    Target view;
    KeyboardMouseDevice kb;
    view.installEventFilter(&kb);
    QVERIFY(kb.isConnected());
    QVERIFY(key(&view, QEvent::KeyPress, Qt::Key_D));
    QCOMPARE(kb.input().translationMmPerS, (Vec3{10, 0, 0}));
    QVERIFY(key(&view, QEvent::KeyPress, Qt::Key_W));
    QCOMPARE(kb.input().translationMmPerS, (Vec3{10, 0, -10}));
    key(&view, QEvent::KeyRelease, Qt::Key_D, Qt::NoModifier, true);  // auto-repeat release: still held
    QCOMPARE(kb.input().translationMmPerS, (Vec3{10, 0, -10}));
    key(&view, QEvent::KeyRelease, Qt::Key_D);
    key(&view, QEvent::KeyRelease, Qt::Key_W);
    QCOMPARE(kb.input().translationMmPerS, (Vec3{0, 0, 0}));
    key(&view, QEvent::KeyPress, Qt::Key_E);
    QCOMPARE(kb.input().translationMmPerS, (Vec3{0, 10, 0}));
    key(&view, QEvent::KeyPress, Qt::Key_Shift, Qt::ShiftModifier);
    QCOMPARE(kb.input().translationMmPerS, (Vec3{0, 2, 0}));  // fine motion
    key(&view, QEvent::KeyRelease, Qt::Key_Shift);
    key(&view, QEvent::KeyRelease, Qt::Key_E);
    kb.setRotationSpeed(0.25);
    key(&view, QEvent::KeyPress, Qt::Key_Up);
    QCOMPARE(kb.input().rotationRadPerS, (Vec3{-0.25, 0, 0}));
    key(&view, QEvent::KeyPress, Qt::Key_Right);
    QCOMPARE(kb.input().rotationRadPerS, (Vec3{-0.25, 0.25, 0}));
    key(&view, QEvent::KeyRelease, Qt::Key_Up);
    key(&view, QEvent::KeyRelease, Qt::Key_Right);
    QCOMPARE(kb.input().rotationRadPerS, (Vec3{0, 0, 0}));
  }

  void clutchAndFocusLoss() {
    Target view;
    KeyboardMouseDevice kb;
    view.installEventFilter(&kb);
    key(&view, QEvent::KeyPress, Qt::Key_C);
    key(&view, QEvent::KeyPress, Qt::Key_A);
    QVERIFY(kb.input().clutch);
    QCOMPARE(kb.input().translationMmPerS[0], -10.0);
    QFocusEvent out(QEvent::FocusOut);
    QCoreApplication::sendEvent(&view, &out);
    QVERIFY(!kb.input().clutch);  // the release went to another window: forget held keys
    QCOMPARE(kb.input().translationMmPerS, (Vec3{0, 0, 0}));
  }

  void actionKeysRequestOncePerPress() {
    Target view;
    KeyboardMouseDevice kb;
    view.installEventFilter(&kb);
    QSignalSpy actions(&kb, &InputDevice::actionRequested);
    QVERIFY(key(&view, QEvent::KeyPress, Qt::Key_Space));
    key(&view, QEvent::KeyPress, Qt::Key_Space, Qt::NoModifier, true);  // auto-repeat
    key(&view, QEvent::KeyRelease, Qt::Key_Space);
    key(&view, QEvent::KeyPress, Qt::Key_BracketLeft);
    key(&view, QEvent::KeyPress, Qt::Key_BracketRight);
    key(&view, QEvent::KeyPress, Qt::Key_B);
    key(&view, QEvent::KeyPress, Qt::Key_Plus, Qt::ShiftModifier);
    key(&view, QEvent::KeyPress, Qt::Key_I);
    QCOMPARE(actions.count(), 6);
    QCOMPARE(actions.at(0).at(0).value<DeviceAction>(), DeviceAction::DrillToggle);
    QCOMPARE(actions.at(1).at(0).value<DeviceAction>(), DeviceAction::BurrPrevious);
    QCOMPARE(actions.at(2).at(0).value<DeviceAction>(), DeviceAction::BurrNext);
    QCOMPARE(actions.at(3).at(0).value<DeviceAction>(), DeviceAction::BurrTypeToggle);
    QCOMPARE(actions.at(4).at(0).value<DeviceAction>(), DeviceAction::BurrNext);
    QCOMPARE(actions.at(5).at(0).value<DeviceAction>(), DeviceAction::IrrigationToggle);
  }

  void shortcutsAndOtherKeysPassThrough() {
    Target view;
    KeyboardMouseDevice kb;
    view.installEventFilter(&kb);
    QSignalSpy actions(&kb, &InputDevice::actionRequested);
    QVERIFY(!key(&view, QEvent::KeyPress, Qt::Key_S, Qt::ControlModifier));  // Ctrl+S: save
    QCOMPARE(kb.input().translationMmPerS, (Vec3{0, 0, 0}));
    QVERIFY(!key(&view, QEvent::KeyPress, Qt::Key_X));
    QVERIFY(!key(&view, QEvent::ShortcutOverride, Qt::Key_Space, Qt::ControlModifier));
    QVERIFY(key(&view, QEvent::ShortcutOverride, Qt::Key_Space));  // ours: claimed before shortcuts
    QCOMPARE(actions.count(), 0);
  }

  void ctrlWheelAdvancesTheBurr() {
    Target view;
    KeyboardMouseDevice kb;
    view.installEventFilter(&kb);
    QWheelEvent plain({0, 0}, {0, 0}, {}, {0, 120}, Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(&view, &plain);
    QCOMPARE(kb.takeAxialStepMm(), 0.0);  // the wheel without Ctrl is the camera's
    QWheelEvent ctrl({0, 0}, {0, 0}, {}, {0, 240}, Qt::NoButton, Qt::ControlModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(&view, &ctrl);
    QCOMPARE(kb.takeAxialStepMm(), 1.0);
    QCOMPARE(kb.takeAxialStepMm(), 0.0);

    // Through the mixer: the burr advances along -axis (the axis points to the handle).
    InputMixer mixer;
    mixer.addDevice(&kb);
    QCoreApplication::sendEvent(&view, &ctrl);
    mixer.tick(0.004);
    QCOMPARE(mixer.current().goal.position, (Vec3{0, 0, -1}));
  }

  void spaceTogglesTheDrillThroughTheMixer() {
    Target view;
    KeyboardMouseDevice kb;
    view.installEventFilter(&kb);
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    mixer.addDevice(&kb);
    key(&view, QEvent::KeyPress, Qt::Key_Space);
    QVERIFY(out.read().drillOn);
    key(&view, QEvent::KeyRelease, Qt::Key_Space);
    key(&view, QEvent::KeyPress, Qt::Key_Space);
    QVERIFY(!out.read().drillOn);
  }

  void helpListsTheBindings() {
    const QString help = KeyboardMouseDevice::helpText();
    for (const char* s : {"W / S", "A / D", "Q / E", "Arrow keys", "Space", "[", "]", "B", "C", "Shift", "wheel", "irrigation"})
      QVERIFY2(help.contains(QLatin1String(s)), s);
  }
};

QTEST_MAIN(TestDevicesKeyboard)
#include "test_devices_keyboard.moc"
