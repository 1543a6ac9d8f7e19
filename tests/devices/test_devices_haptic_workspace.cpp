// The haptic workspace mapping: device frame to patient frame and the force back, the vendors'
// default frames, saving and loading (and a bad saved value is a sentence), and the mixer telling
// a haptic device the rotation its forces need.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "devices/HapticWorkspaceSettings.h"
#include "devices/InputMixer.h"
#include "devices/PoseMath.h"
#include "devices/SimulatedHapticDevice.h"

using namespace fivrs;
using namespace fivrs::devices;

namespace {

bool near(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  return std::abs(a[0] - b[0]) < tol && std::abs(a[1] - b[1]) < tol && std::abs(a[2] - b[2]) < tol;
}

}  // namespace

class TestDevicesHapticWorkspace : public QObject {
  Q_OBJECT
 private slots:
  void mapsPosesAndSendsForcesBack() {
    HapticWorkspace w;
    w.scale = 0.25;
    w.offsetMm = {1, 2, 3};
    w.rotation = quatFromRotationVector({0, 0, M_PI / 2});  // device x -> patient y
    const Pose p = w.toPatient(sim::Pose::fromTipAndAxis({40, 0, 0}, {1, 0, 0}));
    QVERIFY(near(p.position, {1, 12, 3}));
    QVERIFY(near(p.axis(), {0, 1, 0}));
    QVERIFY(near(mapToAnatomy(sim::Pose::fromTipAndAxis({40, 0, 0}, {1, 0, 0}), w).position, p.position));
    // A force along the patient's +y is the device's +x; scale does not touch forces.
    QVERIFY(near(w.forceToDevice({0, 2, 0}), {2, 0, 0}));
    QVERIFY(w.isValid());
    HapticWorkspace bad = w;
    bad.scale = 0;
    QVERIFY(!bad.isValid());
    bad = w;
    bad.rotation = {0, 0, 0, 0};
    QVERIFY(!bad.isValid());
  }

  void vendorFramesPutUpOnSuperior() {
    const HapticWorkspace touch = defaultWorkspace(HapticFrame::OpenHaptics);
    QVERIFY(near(sim::rotate(touch.rotation, {0, 1, 0}), {0, 0, 1}));   // up -> superior
    QVERIFY(near(sim::rotate(touch.rotation, {1, 0, 0}), {1, 0, 0}));   // right -> patient left
    QVERIFY(near(sim::rotate(touch.rotation, {0, 0, 1}), {0, -1, 0}));  // towards the user -> anterior
    const HapticWorkspace dhd = defaultWorkspace(HapticFrame::ForceDimension);
    QVERIFY(near(sim::rotate(dhd.rotation, {0, 0, 1}), {0, 0, 1}));
    QVERIFY(near(sim::rotate(dhd.rotation, {0, 1, 0}), {1, 0, 0}));
    QVERIFY(near(sim::rotate(dhd.rotation, {1, 0, 0}), {0, -1, 0}));
    QVERIFY(defaultWorkspace(HapticFrame::Patient) == HapticWorkspace{});
  }

  void savedAndLoadedPerDevice() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("fivrs.ini")), QSettings::IniFormat);
    HapticWorkspaceSettings s;
    s.mapping.scale = 0.6;
    s.mapping.offsetMm = {-5, 7.5, 100};
    s.mapping.rotation = quatFromRotationVector({0.1, -0.2, 0.3});
    s.absoluteOffset = true;
    s.save(settings, QStringLiteral("openhaptics"));
    HapticWorkspaceSettings fallback;
    fallback.mapping = defaultWorkspace(HapticFrame::ForceDimension);
    QString error;
    const HapticWorkspaceSettings back = HapticWorkspaceSettings::load(settings, QStringLiteral("openhaptics"), fallback, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY(back.mapping == s.mapping);
    QVERIFY(back.absoluteOffset);
    // Nothing saved for the other device: its default.
    const HapticWorkspaceSettings other = HapticWorkspaceSettings::load(settings, QStringLiteral("forcedimension"), fallback, &error);
    QVERIFY(other.mapping == fallback.mapping);
    QVERIFY(!other.absoluteOffset);
    QVERIFY(error.isEmpty());
  }

  void aBadSavedMappingIsASentenceAndTheDefaultIsUsed() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("fivrs.ini")), QSettings::IniFormat);
    HapticWorkspaceSettings fallback;
    fallback.mapping.scale = 0.5;
    const QString key = HapticWorkspaceSettings::settingsKey(QStringLiteral("openhaptics"));
    settings.setValue(key, QStringLiteral("{\"scale\": -2}"));
    QString error;
    HapticWorkspaceSettings s = HapticWorkspaceSettings::load(settings, QStringLiteral("openhaptics"), fallback, &error);
    QVERIFY(s.mapping == fallback.mapping);
    QVERIFY2(error.contains(QLatin1String("\"scale\" must be a positive number")) && error.contains(key) &&
                 error.contains(settings.fileName()) && error.contains(QLatin1String("default mapping is used")),
             qPrintable(error));
    settings.setValue(key, QStringLiteral("{\"rotation_xyzw\": [0, 0, 1]}"));
    s = HapticWorkspaceSettings::load(settings, QStringLiteral("openhaptics"), fallback, &error);
    QVERIFY2(error.contains(QLatin1String("array of 4 finite numbers")), qPrintable(error));
    settings.setValue(key, QStringLiteral("not json"));
    s = HapticWorkspaceSettings::load(settings, QStringLiteral("openhaptics"), fallback, &error);
    QVERIFY2(error.contains(QLatin1String("not a JSON object")), qPrintable(error));
    // Missing fields keep the default's.
    HapticWorkspaceSettings partial;
    QVERIFY(HapticWorkspaceSettings::fromJson(QJsonObject{{QStringLiteral("scale"), 2.0}}, fallback, &partial, &error));
    QCOMPARE(partial.mapping.scale, 2.0);
    QVERIFY(partial.mapping.rotation == fallback.mapping.rotation);
  }

  void theMixerGivesTheDeviceItsForceFrame() {
    InputMixer mixer;
    SimulatedHapticDevice stylus;
    mixer.addDevice(&stylus);
    HapticWorkspace w;
    w.rotation = quatFromRotationVector({M_PI / 2, 0, 0});  // device y -> patient z
    mixer.setHapticWorkspace(w);
    stylus.setForce({0, 0, 1.5});  // pushing up, out of the bone
    QVERIFY(near(stylus.lastForce(), {0, 1.5, 0}));
    stylus.setForce({0, 0, 50});
    QVERIFY(near(stylus.lastForce(), {0, stylus.maxForceN(), 0}));
    // A device added later gets the mapping's rotation too.
    SimulatedHapticDevice second;
    mixer.addDevice(&second);
    second.setForce({0, 0, 1});
    QVERIFY(near(second.lastForce(), {0, 1, 0}));
  }

  // KeepGoal: a device that attaches mid-session continues from where the drill is.
  void keepGoalNeverMakesTheDrillJump() {
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    mixer.setGoal(sim::Pose::fromTipAndAxis({5, 6, 7}, {0, 0, 1}));
    SimulatedHapticDevice stylus;
    stylus.setStylusPose(sim::Pose::fromTipAndAxis({100, -40, 80}, {0, 0, 1}));
    mixer.setHapticWorkspace(defaultWorkspace(HapticFrame::OpenHaptics), InputMixer::WorkspaceAnchor::KeepGoal);
    mixer.addDevice(&stylus);
    mixer.tick(0.004);
    QVERIFY(near(out.read().goal.position, {5, 6, 7}, 1e-9));
    stylus.setStylusPose(sim::Pose::fromTipAndAxis({100, -39, 80}, {0, 0, 1}));  // 1 mm up on the Touch
    mixer.tick(0.004);
    QVERIFY(near(out.read().goal.position, {5, 6, 8}, 1e-9));  // 1 mm superior
    // A session that places the drill (DrillSession::start) re-anchors the stylus there.
    mixer.setGoal(sim::Pose::fromTipAndAxis({-20, 0, 0}, {0, 0, 1}));
    mixer.tick(0.004);
    QVERIFY(near(out.read().goal.position, {-20, 0, 0}, 1e-9));
    stylus.setStylusPose(sim::Pose::fromTipAndAxis({102, -39, 80}, {0, 0, 1}));  // 2 mm right
    mixer.tick(0.004);
    QVERIFY(near(out.read().goal.position, {-18, 0, 0}, 1e-9));
  }

  // Stylus button 2: the drill holds and the stylus steers the camera (motion-frame velocities,
  // as the SpaceMouse's camera mode); on release the drill continues from where it held.
  void cameraButtonSteersTheViewAndHoldsTheDrill() {
    sim::LatestValue<sim::DrillInput> out;
    InputMixer mixer(&out);
    SimulatedHapticDevice stylus;
    mixer.addDevice(&stylus);
    HapticWorkspace w;
    w.scale = 2.0;
    mixer.setHapticWorkspace(w);
    // The camera looks along LPS: screen-right is patient +y (a quarter turn about z).
    mixer.setMotionFrame(quatFromRotationVector({0, 0, M_PI / 2}));
    stylus.setStylusPose(sim::Pose::fromTipAndAxis({1, 0, 0}, {0, 0, 1}));
    mixer.tick(0.01);
    const Vec3 held = out.read().goal.position;
    QVERIFY(near(held, {2, 0, 0}, 1e-9));
    QSignalSpy camera(&mixer, &InputMixer::cameraMotion);
    stylus.setCameraButton(true);
    mixer.tick(0.01);  // the press: the reference pose
    stylus.setStylusPose(sim::Pose::fromTipAndAxis({1, 0.5, 0}, {0, 0, 1}));  // 1 mm patient +y in 10 ms
    mixer.tick(0.01);
    QVERIFY(near(out.read().goal.position, held, 1e-9));  // the drill holds
    QVERIFY(!out.read().clutch);                          // and it is not a clutch for the recording
    QCOMPARE(camera.count(), 1);
    QVERIFY2(near(camera.at(0).at(0).value<Vec3>(), {100, 0, 0}, 1e-6), "100 mm/s to the screen's right");
    QVERIFY(near(camera.at(0).at(1).value<Vec3>(), {0, 0, 0}, 1e-9));
    QCOMPARE(camera.at(0).at(2).toDouble(), 0.01);
    // A twist about patient z (the motion frame's z too: the frame turns about z) turns the view.
    stylus.setStylusPose({{1, 0.5, 0}, quatFromRotationVector({0, 0, 0.02})});
    mixer.tick(0.01);
    QCOMPARE(camera.count(), 2);
    QVERIFY(near(camera.at(1).at(1).value<Vec3>(), {0, 0, 2.0}, 1e-6));  // 2 rad/s about the view axis
    stylus.setCameraButton(false);
    stylus.setStylusPose(sim::Pose::fromTipAndAxis({1.5, 0.5, 0}, {0, 0, 1}));
    mixer.tick(0.01);
    QCOMPARE(camera.count(), 2);
    QVERIFY(near(out.read().goal.position, held, 1e-9));  // re-anchored on release
    stylus.setStylusPose(sim::Pose::fromTipAndAxis({2.0, 0.5, 0}, {0, 0, 1}));
    mixer.tick(0.01);
    QVERIFY(near(out.read().goal.position, add(held, {1, 0, 0}), 1e-9));
  }
};

QTEST_MAIN(TestDevicesHapticWorkspace)
#include "test_devices_haptic_workspace.moc"
