#include "StereoRig.h"

#include <algorithm>
#include <cmath>

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>

namespace fivrs {

namespace {
constexpr double kPi = 3.14159265358979323846;
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
}  // namespace

double StereoRig::convergenceDistance(vtkCamera* head, const HeadsetProfile& p) {
  return p.convergenceMm > 0 ? p.convergenceMm : std::max(head->GetDistance(), 1e-3);
}

double StereoRig::verticalFovDeg(vtkCamera* head, const HeadsetProfile& p) {
  return p.verticalFovDeg > 0 ? p.verticalFovDeg : head->GetViewAngle();
}

EyeView StereoRig::eyeView(vtkCamera* head, const HeadsetProfile& p, int eye, double aspect) {
  EyeView v;
  // VTK's own orthonormal camera frame (rows of the view matrix: right, up, backwards), so the
  // eyes share exactly the head's orientation even when its view-up is not orthogonal.
  vtkMatrix4x4* view = head->GetViewTransformMatrix();
  for (int a = 0; a < 3; ++a) {
    v.right[a] = view->GetElement(0, a);
    v.viewUp[a] = view->GetElement(1, a);
  }
  const double offset = (eye == 0 ? -0.5 : 0.5) * p.ipdMm;
  const double* pos = head->GetPosition();
  const double* focal = head->GetFocalPoint();
  for (int a = 0; a < 3; ++a) {
    v.position[a] = pos[a] + offset * v.right[a];
    v.focalPoint[a] = focal[a] + offset * v.right[a];
  }
  const double* range = head->GetClippingRange();
  v.nearMm = range[0];
  v.farMm = std::max(range[1], range[0] * 1.001);
  v.fovDeg = verticalFovDeg(head, p);

  // The head frustum's window on the zero-parallax plane, seen from the shifted eye and scaled
  // back to the near plane.
  const double d = convergenceDistance(head, p);
  const double halfH = d * std::tan(0.5 * v.fovDeg * kPi / 180.0);
  const double halfW = halfH * aspect;
  const double k = v.nearMm / d;
  const double l = (-halfW - offset) * k, r = (halfW - offset) * k, b = -halfH * k, t = halfH * k;
  const double n = v.nearMm, f = v.farMm;
  v.frustum[0] = l, v.frustum[1] = r, v.frustum[2] = b, v.frustum[3] = t;
  v.projection = {2 * n / (r - l), 0, (r + l) / (r - l), 0,
                  0, 2 * n / (t - b), (t + b) / (t - b), 0,
                  0, 0, -(f + n) / (f - n), -2 * f * n / (f - n),
                  0, 0, -1, 0};
  return v;
}

void StereoRig::apply(const EyeView& v, vtkCamera* camera) {
  camera->SetPosition(v.position.data());
  camera->SetFocalPoint(v.focalPoint.data());
  camera->SetViewUp(v.viewUp.data());
  camera->SetClippingRange(v.nearMm, v.farMm);
  camera->SetViewAngle(v.fovDeg);  // for code that reads it (pan speed); the matrix decides
  camera->SetParallelProjection(0);
  vtkNew<vtkMatrix4x4> m;
  m->DeepCopy(v.projection.data());
  camera->SetExplicitProjectionTransformMatrix(m);
  camera->UseExplicitProjectionTransformMatrixOn();
}

std::optional<Vec2> StereoRig::project(const EyeView& v, const Vec3& world) {
  Vec3 back;  // the camera looks down -back
  for (int a = 0; a < 3; ++a) back[a] = v.position[a] - v.focalPoint[a];
  const double len = std::sqrt(dot(back, back));
  for (double& c : back) c /= len;
  const Vec3 rel{world[0] - v.position[0], world[1] - v.position[1], world[2] - v.position[2]};
  const double ex = dot(rel, v.right), ey = dot(rel, v.viewUp), ez = dot(rel, back);
  if (ez >= 0) return std::nullopt;
  const double* P = v.projection.data();
  const double cx = P[0] * ex + P[2] * ez, cy = P[5] * ey + P[6] * ez, cw = -ez;
  return Vec2{0.5 * (cx / cw + 1.0), 0.5 * (cy / cw + 1.0)};
}

double StereoRig::predictedDisparity(double ipd, double d, double z, double vfovDeg, double aspect) {
  return ipd * (1.0 - d / z) / (2.0 * d * std::tan(0.5 * vfovDeg * kPi / 180.0) * aspect);
}

}  // namespace fivrs
