// The pose math on GLM (sim/streams/Pose.cpp, devices/PoseMath.h) against rotations known by
// hand: quarter turns, composition, the rotation vector, the drill axis and its degenerate cases.
#include <QtTest>

#include <cmath>

#include "devices/PoseMath.h"
#include "sim/streams/Pose.h"

using namespace fivrs;
using namespace fivrs::sim;

namespace {
constexpr double kPi = 3.14159265358979323846;

bool near(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  return std::abs(a[0] - b[0]) < tol && std::abs(a[1] - b[1]) < tol && std::abs(a[2] - b[2]) < tol;
}
QByteArray text(const Vec3& v) { return QByteArray::number(v[0]) + " " + QByteArray::number(v[1]) + " " + QByteArray::number(v[2]); }
}  // namespace

class TestPose : public QObject {
  Q_OBJECT
 private slots:
  void quarterTurns() {
    const double s = std::sqrt(0.5);
    const Quat aboutZ{0, 0, s, s};  // 90 degrees about +z
    QVERIFY2(near(rotate(aboutZ, {1, 0, 0}), {0, 1, 0}), text(rotate(aboutZ, {1, 0, 0})));
    QVERIFY(near(rotate(aboutZ, {0, 1, 0}), {-1, 0, 0}));
    QVERIFY(near(rotate(aboutZ, {0, 0, 1}), {0, 0, 1}));
    const Quat aboutX{s, 0, 0, s};
    QVERIFY(near(rotate(aboutX, {0, 1, 0}), {0, 0, 1}));
  }

  void compositionAndRotationVectors() {
    const Quat z = devices::quatFromRotationVector({0, 0, kPi / 2});
    const Quat x = devices::quatFromRotationVector({kPi / 2, 0, 0});
    QVERIFY(near(rotate(z, {1, 0, 0}), {0, 1, 0}));
    // (z * x) v = z (x v): first about x, then about z.
    const Vec3 v{0.3, -0.7, 0.2};
    QVERIFY(near(rotate(devices::quatMultiply(z, x), v), rotate(z, rotate(x, v))));
    QVERIFY(near(rotate(devices::quatMultiply(z, devices::quatConjugate(z)), v), v));
    const Quat n = devices::quatNormalized({0, 0, 2, 2});
    QVERIFY(std::abs(n[2] - std::sqrt(0.5)) < 1e-15 && std::abs(n[3] - std::sqrt(0.5)) < 1e-15);
    QCOMPARE(devices::quatNormalized({0, 0, 0, 0}), (Quat{0, 0, 0, 1}));       // degenerate: identity
    QCOMPARE(devices::quatFromRotationVector({0, 0, 0}), (Quat{0, 0, 0, 1}));  // no rotation
  }

  void drillAxis() {
    for (const Vec3& a : {Vec3{0, 0, 1}, Vec3{1, 0, 0}, Vec3{0.2, -0.5, 0.8}, Vec3{0, 0, -1}}) {
      const Pose p = Pose::fromTipAndAxis({1, 2, 3}, {3 * a[0], 3 * a[1], 3 * a[2]});
      const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
      QVERIFY2(near(p.axis(), {a[0] / n, a[1] / n, a[2] / n}), text(p.axis()));
      QCOMPARE(p.position, (Vec3{1, 2, 3}));
    }
    QCOMPARE(Pose::fromTipAndAxis({0, 0, 0}, {0, 0, 0}).rotation, (Quat{0, 0, 0, 1}));  // no axis: +z
  }
};

QTEST_GUILESS_MAIN(TestPose)
#include "test_pose.moc"
