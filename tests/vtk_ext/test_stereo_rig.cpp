// The HMD eye views (StereoRig): eyes at +-IPD/2 along the head camera's right vector, parallel
// axes, off-axis frusta converging on the zero-parallax plane. Checked through VTK's own camera
// matrices (what the renderer will use), headless.
#include <QtTest>

#include <cmath>

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>

#include "vtk_ext/StereoRig.h"

using namespace fivrs;

namespace {

// An oblique head camera: looking from anterior-left-above at a point, 300 mm away.
void setHead(vtkCamera* head) {
  head->SetFocalPoint(10, 20, 30);
  head->SetPosition(10 - 150, 20 - 240, 30 + 90);
  head->SetViewUp(0.1, 0.2, 1.0);  // not orthogonal to the view direction on purpose
  head->SetViewAngle(30);
  head->SetClippingRange(50, 2000);
}

// The world point at depth z in front of the head, x mm to its right and y mm up.
Vec3 pointAt(vtkCamera* head, double x, double y, double z) {
  vtkMatrix4x4* v = head->GetViewTransformMatrix();
  const double* p = head->GetPosition();
  Vec3 w;
  for (int a = 0; a < 3; ++a)
    w[a] = p[a] + x * v->GetElement(0, a) + y * v->GetElement(1, a) - z * v->GetElement(2, a);
  return w;
}

// Through VTK: world -> normalised eye image (0..1) with the camera's composite matrix.
Vec2 vtkProject(vtkCamera* camera, const Vec3& w, double aspect) {
  vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  const double in[4] = {w[0], w[1], w[2], 1.0};
  double out[4];
  m->MultiplyPoint(in, out);
  return {0.5 * (out[0] / out[3] + 1), 0.5 * (out[1] / out[3] + 1)};
}

HeadsetProfile profile(double ipd, double convergence, double fov) {
  HeadsetProfile p;
  HeadsetProfile::preset("vive-pro", &p);
  p.ipdMm = ipd;
  p.convergenceMm = convergence;
  p.verticalFovDeg = fov;
  return p;
}

}  // namespace

class TestStereoRig : public QObject {
  Q_OBJECT
 private slots:
  void eyesSitOnTheRightVectorLookingParallel() {
    vtkNew<vtkCamera> head;
    setHead(head);
    const HeadsetProfile p = profile(63, 0, 110);
    const EyeView l = StereoRig::eyeView(head, p, 0, 0.9), r = StereoRig::eyeView(head, p, 1, 0.9);
    vtkMatrix4x4* v = head->GetViewTransformMatrix();
    double sep = 0, along = 0;
    for (int a = 0; a < 3; ++a) {
      const double d = r.position[a] - l.position[a];
      sep += d * d;
      along += d * v->GetElement(0, a);
      // Midpoint = head; same view direction (not toed in).
      QVERIFY(std::abs(0.5 * (l.position[a] + r.position[a]) - head->GetPosition()[a]) < 1e-9);
      const double dl = l.focalPoint[a] - l.position[a], dh = head->GetFocalPoint()[a] - head->GetPosition()[a];
      QVERIFY(std::abs(dl - dh) < 1e-9);
    }
    QVERIFY(std::abs(std::sqrt(sep) - 63.0) < 1e-9);
    QVERIFY(std::abs(along - 63.0) < 1e-9);  // left to right is +right
    // Off-axis: the frusta lean towards each other (left eye's frustum shifted right).
    QVERIFY(l.frustum[0] + l.frustum[1] > 0 && r.frustum[0] + r.frustum[1] < 0);
    QVERIFY(std::abs(l.frustum[2] + l.frustum[3]) < 1e-12);
  }

  void zeroParallaxPlaneHasNoDisparity() {
    vtkNew<vtkCamera> head, left, right;
    setHead(head);
    const double aspect = 0.9;
    for (double convergence : {0.0, 400.0}) {
      const HeadsetProfile p = profile(63, convergence, 100);
      const double d = StereoRig::convergenceDistance(head, p);
      QCOMPARE(d, convergence > 0 ? convergence : head->GetDistance());
      const EyeView l = StereoRig::eyeView(head, p, 0, aspect), r = StereoRig::eyeView(head, p, 1, aspect);
      StereoRig::apply(l, left);
      StereoRig::apply(r, right);
      for (double x : {-80.0, 0.0, 55.0})
        for (double y : {-60.0, 0.0, 40.0}) {
          const Vec3 w = pointAt(head, x, y, d);
          const Vec2 pl = vtkProject(left, w, 2.0), pr = vtkProject(right, w, 2.0);  // aspect ignored
          QVERIFY2(std::abs(pl[0] - pr[0]) < 1e-9 && std::abs(pl[1] - pr[1]) < 1e-9, "disparity on the plane");
          // Our own projection agrees with VTK's.
          const auto ours = StereoRig::project(l, w);
          QVERIFY(ours && std::abs((*ours)[0] - pl[0]) < 1e-9 && std::abs((*ours)[1] - pl[1]) < 1e-9);
        }
      // On the plane the eye images show the head frustum's window: its corner maps to (1, 1).
      const double halfH = d * std::tan(50.0 * M_PI / 180.0);
      const Vec2 corner = vtkProject(left, pointAt(head, halfH * aspect, halfH, d), 1.0);
      QVERIFY(std::abs(corner[0] - 1.0) < 1e-9 && std::abs(corner[1] - 1.0) < 1e-9);
    }
  }

  void fartherPointsHaveThePredictedDisparity() {
    vtkNew<vtkCamera> head, left, right;
    setHead(head);
    const double aspect = 0.9, fov = 100, d = 400;
    const HeadsetProfile p = profile(63, d, fov);
    StereoRig::apply(StereoRig::eyeView(head, p, 0, aspect), left);
    StereoRig::apply(StereoRig::eyeView(head, p, 1, aspect), right);
    for (double z : {200.0, 600.0, 800.0, 1600.0}) {
      const Vec3 w = pointAt(head, 12, -7, z);
      const Vec2 pl = vtkProject(left, w, 1.0), pr = vtkProject(right, w, 1.0);
      const double expected = StereoRig::predictedDisparity(63, d, z, fov, aspect);
      // ipd * (1 - D/z) over the window width 2 D tan(fov/2) aspect, in eye-image widths.
      const double byHand = 63 * (1 - d / z) / (2 * d * std::tan(fov / 2 * M_PI / 180) * aspect);
      QVERIFY(std::abs(expected - byHand) < 1e-12);
      QVERIFY2(std::abs((pr[0] - pl[0]) - expected) < 1e-9, qPrintable(QString("z %1").arg(z)));
      QVERIFY(std::abs(pr[1] - pl[1]) < 1e-9);  // no vertical disparity
      // Farther than the plane: uncrossed (right eye sees it further right).
      QVERIFY((z > d) == (pr[0] > pl[0]));
    }
    // Zero IPD: both eyes are the head, with the head's own symmetric frustum.
    const HeadsetProfile mono = profile(0, d, fov);
    StereoRig::apply(StereoRig::eyeView(head, mono, 0, aspect), left);
    vtkNew<vtkCamera> symmetric;
    symmetric->DeepCopy(head);
    symmetric->SetViewAngle(fov);
    const Vec3 w = pointAt(head, 30, 20, 700);
    const Vec2 a = vtkProject(left, w, aspect), b = vtkProject(symmetric, w, aspect);
    QVERIFY(std::abs(a[0] - b[0]) < 1e-9 && std::abs(a[1] - b[1]) < 1e-9);
  }

  void fovFollowsTheCameraWhenZero() {
    vtkNew<vtkCamera> head;
    setHead(head);
    QCOMPARE(StereoRig::verticalFovDeg(head, profile(63, 0, 0)), 30.0);
    QCOMPARE(StereoRig::verticalFovDeg(head, profile(63, 0, 90)), 90.0);
  }
};

QTEST_GUILESS_MAIN(TestStereoRig)
#include "test_stereo_rig.moc"
