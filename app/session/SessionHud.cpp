#include "SessionHud.h"

#include <cmath>

#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "render/CriticalDistanceRamp.h"

namespace fivrs::session {

HudText hudText(const HudState& s) {
  HudText t;
  t.topLeft = QStringLiteral("%1\nspeed %2 %  drill %3")
                  .arg(s.burr)
                  .arg(int(std::lround(100.0 * s.speed)))
                  .arg(s.drillOn ? QStringLiteral("ON") : QStringLiteral("off"));
  if (s.recording) {
    const int seconds = int(s.recordingS);
    t.topRight = QStringLiteral("REC %1:%2").arg(seconds / 60).arg(seconds % 60, 2, 10, QLatin1Char('0'));
  }
  if (!s.warning.isEmpty()) t.bottom = QStringLiteral("WARNING: %1").arg(s.warning);
  t.status = s.status;
  if (!s.instructor.isEmpty()) t.instructor = QStringLiteral("Instructor: %1").arg(s.instructor);
  if (!s.nearest.isEmpty()) {
    t.distance = QString::fromStdString(criticalDistanceText(s.nearest.toStdString(), s.nearestMm));
    const RampColour c = criticalDistanceColour(s.nearestMm);
    t.distanceRgb[0] = c.r, t.distanceRgb[1] = c.g, t.distanceRgb[2] = c.b;
  }
  return t;
}

namespace {
vtkSmartPointer<vtkTextActor> makeText(vtkRenderer* renderer, double x, double y, int justify, int vjustify,
                                       const double colour[3], int size) {
  auto a = vtkSmartPointer<vtkTextActor>::New();
  a->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  a->GetPositionCoordinate()->SetValue(x, y);
  vtkTextProperty* p = a->GetTextProperty();
  p->SetFontSize(size);
  p->SetColor(colour[0], colour[1], colour[2]);
  p->SetJustification(justify);
  p->SetVerticalJustification(vjustify);
  p->SetBold(true);
  p->SetShadow(true);
  a->SetVisibility(false);
  renderer->AddActor2D(a);
  return a;
}

void show(vtkTextActor* actor, const QString& text) {
  actor->SetInput(text.toUtf8().constData());
  actor->SetVisibility(!text.isEmpty());
}
}  // namespace

SessionHud::SessionHud(vtkRenderer* renderer, double scale, double inset) {
  const double white[3] = {1, 1, 1}, red[3] = {1.0, 0.2, 0.15}, amber[3] = {1.0, 0.8, 0.3};
  const int size = int(std::lround(18 * scale));
  const double lo = inset, hi = 1.0 - inset;
  topLeft_ = makeText(renderer, lo, hi, VTK_TEXT_LEFT, VTK_TEXT_TOP, white, size);
  topRight_ = makeText(renderer, hi, hi, VTK_TEXT_RIGHT, VTK_TEXT_TOP, red, size);
  bottom_ = makeText(renderer, 0.5, lo + 0.06, VTK_TEXT_CENTERED, VTK_TEXT_BOTTOM, red, int(std::lround(22 * scale)));
  status_ = makeText(renderer, 0.5, lo, VTK_TEXT_CENTERED, VTK_TEXT_BOTTOM, amber, size);
  // Below the corners' two lines: in a headset's eye the corners come close to the centre.
  distance_ = makeText(renderer, 0.5, hi - 0.1, VTK_TEXT_CENTERED, VTK_TEXT_TOP, white, size);
  const double cyan[3] = {0.5, 0.9, 1.0};
  instructor_ = makeText(renderer, 0.5, hi - 0.16, VTK_TEXT_CENTERED, VTK_TEXT_TOP, cyan, size);
}

SessionHud::~SessionHud() = default;

void SessionHud::update(const HudState& state) {
  const HudText t = hudText(state);
  if (t.topLeft != text_.topLeft) show(topLeft_, t.topLeft);
  if (t.topRight != text_.topRight) show(topRight_, t.topRight);
  if (t.bottom != text_.bottom) show(bottom_, t.bottom);
  if (t.status != text_.status) show(status_, t.status);
  if (t.distance != text_.distance) show(distance_, t.distance);
  if (t.instructor != text_.instructor) show(instructor_, t.instructor);
  distance_->GetTextProperty()->SetColor(t.distanceRgb[0], t.distanceRgb[1], t.distanceRgb[2]);
  text_ = t;
}

}  // namespace fivrs::session
