// The Devices dock's haptic workspace: it finds the connected haptic device, shows the mixer's
// mapping, and Apply and save both uses the new scale and turn and keeps them for that device kind.
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "devices/DevicesModel.h"
#include "devices/HapticWorkspaceSettings.h"
#include "devices/InputMixer.h"
#include "devices/PoseMath.h"
#include "devices/SimulatedHapticDevice.h"
#include "widgets/HapticWorkspaceBox.h"

using namespace fivrs;

class TestHapticWorkspaceBox : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(settingsDir_.isValid());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
    QCoreApplication::setOrganizationName(QStringLiteral("fivrs-test"));
    QCoreApplication::setApplicationName(QStringLiteral("haptic-workspace-box"));
  }

  void appliesAndSavesTheMapping() {
    devices::DevicesModel model;
    model.setRefreshInterval(0);
    devices::InputMixer mixer;
    HapticWorkspaceBox box(&model, &mixer);
    QVERIFY(!box.applyButton()->isEnabled());  // no haptic device yet

    devices::SimulatedHapticDevice stylus;
    mixer.addDevice(&stylus);
    model.addDevice(&stylus);
    QCOMPARE(box.device(), &stylus);
    QVERIFY(box.applyButton()->isEnabled());
    QCOMPARE(box.scaleBox()->value(), 1.0);
    QCOMPARE(box.turnBox()->value(), 0);

    box.scaleBox()->setValue(0.5);
    box.turnBox()->setValue(90);
    box.applyButton()->click();
    const devices::HapticWorkspace& w = mixer.hapticWorkspace();
    QCOMPARE(w.scale, 0.5);
    // Turned a quarter about the patient's vertical: the device's x now points to patient +y.
    const Vec3 x = sim::rotate(w.rotation, {1, 0, 0});
    QVERIFY(std::abs(x[1] - 1.0) < 1e-9);
    // The force goes back through the same turn.
    stylus.setForce({0, 1, 0});
    QVERIFY(std::abs(stylus.lastForce()[0] - 1.0) < 1e-9);

    QSettings settings;
    const devices::HapticWorkspaceSettings saved =
        devices::HapticWorkspaceSettings::load(settings, stylus.workspaceKey(), {});
    QVERIFY(saved.mapping == w);

    // A fresh box shows what is in use.
    HapticWorkspaceBox again(&model, &mixer);
    QCOMPARE(again.scaleBox()->value(), 0.5);
    QCOMPARE(again.turnBox()->value(), 90);
  }

 private:
  QTemporaryDir settingsDir_;
};

QTEST_MAIN(TestHapticWorkspaceBox)
#include "test_haptic_workspace_box.moc"
