// A drilling session with an OpenHaptics device, end to end and headless: the stand-in libHD.so
// (tests/devices/standin) plays a Touch pressing into the top of a bone block through the device's
// own axes; the session's haptic thread computes the contact force in the patient frame and the
// Touch receives it in its own frame, within its maximum; a lost cable stops the drill.
#include <QSignalSpy>
#include <QtTest>
#include <cmath>
#include <vector>

#include "../sim/DrillFixtures.h"
#include "app/drilling/DrillSession.h"
#include "devices/InputMixer.h"
#include "devices/OpenHapticsDevice.h"
#include "devices/standin/StandInControl.h"
#include "model/Document.h"
#include "sim/streams/PoseGlm.h"

using namespace fivrs;

namespace {

FivrsStandInSample stylusAt(const Vec3& tipInDevice) {
  // Handle up in the Touch's frame (+y), so the drill points down into the block.
  const sim::Pose p = sim::Pose::fromTipAndAxis(tipInDevice, {0, 1, 0});
  const glm::dmat3 m = glm::mat3_cast(sim::toGlm(p.rotation));
  FivrsStandInSample s{};
  for (int i = 0; i < 3; ++i) s.positionMm[i] = tipInDevice[std::size_t(i)];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s.rotation[r * 3 + c] = m[c][r];
  return s;
}

Vec3 lastForce() {
  const int n = fivrs_standin_hd_forces(nullptr, 0);
  std::vector<double> xyz(std::size_t(3 * n));
  fivrs_standin_hd_forces(xyz.data(), n);
  if (n == 0) return {0, 0, 0};
  return {xyz[std::size_t(3 * n - 3)], xyz[std::size_t(3 * n - 2)], xyz[std::size_t(3 * n - 1)]};
}

}  // namespace

class TestDrillSessionHaptic : public QObject {
  Q_OBJECT
 private slots:
  void theTouchFeelsTheBoneInItsOwnFrameAndALostCableStopsTheDrill() {
    Document document;
    document.addDataset(test::makeBlock(10.0, 0.25));
    DrillSession session(&document);
    QString error;
    QVERIFY2(session.start(&error), qPrintable(error));

    // 300 ms above the block, then pressed 3 mm down (Touch +y is up).
    fivrs_standin_hd_reset();
    std::vector<FivrsStandInSample> path(300, stylusAt({0, 14, 0}));
    path.push_back(stylusAt({0, 11, 0}));
    fivrs_standin_hd_set_trajectory(path.data(), int(path.size()));
    auto touch = devices::OpenHapticsDevice::open(QStringLiteral(FIVRS_STANDIN_HD), &error);
    QVERIFY2(touch, qPrintable(error));
    // A machine busy linking must not look like a stalled servo loop (test_devices_haptic_backends
    // covers the stall).
    touch->setStallTimeoutMs(10000);
    session.mixer()->addDevice(touch.get());
    session.setHapticDevice(touch.get());
    QCOMPARE(session.parameters().maxForceN, touch->maxForceN());  // capped to the Touch's 3.3 N
    // The Touch's default frame (up -> superior), its origin over the block's centre column.
    devices::HapticWorkspace ws = touch->defaultWorkspace();
    ws.offsetMm = {5, 5, 0};
    session.mixer()->setHapticWorkspace(ws);
    QSignalSpy log(&session, &DrillSession::eventLogged);

    // The bone pushes the burr up: patient +z, which is the Touch's +y.
    QTRY_VERIFY2_WITH_TIMEOUT(lastForce()[1] > 0.3,
                              qPrintable(QStringLiteral("force %1 %2 %3, device %4 %5")
                                             .arg(lastForce()[0]).arg(lastForce()[1]).arg(lastForce()[2])
                                             .arg(QString::fromUtf8(devices::connectionStateName(touch->connectionState())),
                                                  touch->statusMessage())),
                              10000);
    const Vec3 f = lastForce();
    QVERIFY2(std::abs(f[0]) < 0.2 * f[1] && std::abs(f[2]) < 0.2 * f[1],
             qPrintable(QStringLiteral("%1 %2 %3").arg(f[0]).arg(f[1]).arg(f[2])));
    QVERIFY(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) <= touch->maxForceN() + 1e-9);
    QCOMPARE(session.state().removedVolumeMm3, 0.0);

    session.mixer()->toggleDrill();
    QTRY_VERIFY_WITH_TIMEOUT(session.state().drillOn, 3000);
    fivrs_standin_hd_inject_error(0x0302, -1);  // HD_COMM_ERROR: the cable is pulled
    QTRY_VERIFY_WITH_TIMEOUT(!session.state().drillOn, 1000);
    QCOMPARE(touch->connectionState(), devices::ConnectionState::Error);
    bool said = false;
    for (const QList<QVariant>& e : log)
      said = said || e.at(0).toString().contains(QLatin1String("Communication with the haptic device was lost"));
    QVERIFY(said);
    session.setHapticDevice(nullptr);
    session.mixer()->removeDevice(touch.get());
    session.stop();
  }
};

QTEST_MAIN(TestDrillSessionHaptic)
#include "test_drill_session_haptic.moc"
