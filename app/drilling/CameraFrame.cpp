#include "CameraFrame.h"

#include <cmath>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "DrillSession.h"
#include "devices/InputMixer.h"
#include "vtk_ext/RecordingCameras.h"
#include "widgets/View3DWidget.h"

namespace fivrs {

sim::Quat cameraFrame(vtkCamera* camera) {
  double d[3], up[3];
  camera->GetDirectionOfProjection(d);
  camera->GetViewUp(up);
  const double z[3] = {-d[0], -d[1], -d[2]};
  double x[3] = {up[1] * z[2] - up[2] * z[1], up[2] * z[0] - up[0] * z[2], up[0] * z[1] - up[1] * z[0]};
  const double xl = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  if (xl < 1e-9) return {0, 0, 0, 1};
  for (double& c : x) c /= xl;
  const double y[3] = {z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]};
  // Rotation matrix with columns x, y, z -> quaternion (Shepperd).
  const double m00 = x[0], m11 = y[1], m22 = z[2];
  const double tr = m00 + m11 + m22;
  sim::Quat q;
  if (tr > 0) {
    const double s = 2 * std::sqrt(tr + 1);
    q = {(y[2] - z[1]) / s, (z[0] - x[2]) / s, (x[1] - y[0]) / s, 0.25 * s};
  } else if (m00 > m11 && m00 > m22) {
    const double s = 2 * std::sqrt(1 + m00 - m11 - m22);
    q = {0.25 * s, (y[0] + x[1]) / s, (z[0] + x[2]) / s, (y[2] - z[1]) / s};
  } else if (m11 > m22) {
    const double s = 2 * std::sqrt(1 + m11 - m00 - m22);
    q = {(y[0] + x[1]) / s, 0.25 * s, (z[1] + y[2]) / s, (z[0] - x[2]) / s};
  } else {
    const double s = 2 * std::sqrt(1 + m22 - m00 - m11);
    q = {(z[0] + x[2]) / s, (z[1] + y[2]) / s, 0.25 * s, (x[1] - y[0]) / s};
  }
  return q;
}

namespace {
// What every view shows of the drill: pose, burr, running, warning.
template <typename Target>
void drawDrill(Target* target, DrillSession* session) {
  const sim::DrillState& s = session->state();
  target->setDrill(s.burr.position, s.burr.axis(), s.burrSpec.diameterMm, s.burrSpec.type == sim::BurrType::Diamond,
                   s.drillOn && s.speed > 0, !session->warningText().isEmpty());
}
}  // namespace

void showDrillIn(View3DWidget* view, DrillSession* session) {
  drawDrill(view, session);
  session->mixer()->setMotionFrame(cameraFrame(view->renderer()->GetActiveCamera()));
}

void showDrillIn(RecordingCameras* cameras, DrillSession* session) { drawDrill(cameras, session); }

}  // namespace fivrs
