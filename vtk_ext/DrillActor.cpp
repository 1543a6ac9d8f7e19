#include "DrillActor.h"

#include <cmath>

#include <vtkActor.h>
#include <vtkAssembly.h>
#include <vtkCylinderSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>

#include "VolumeScene.h"

namespace fivrs {

namespace {
constexpr double kShaftRadius = 0.5, kShaftLength = 12.0;  // as the simulation's shaft spheres
constexpr double kNoseRadius = 2.4, kNoseLength = 40.0;

vtkSmartPointer<vtkActor> makeActor(vtkAlgorithm* source, double r, double g, double b) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetSpecular(0.6);
  actor->GetProperty()->SetSpecularPower(40);
  return actor;
}

// A cylinder along +z (drill axis) from z0 to z0 + length. vtkCylinderSource is along y, centred.
vtkSmartPointer<vtkActor> makeTube(double radius, double z0, double length, double r, double g, double b) {
  vtkNew<vtkCylinderSource> c;
  c->SetRadius(radius);
  c->SetHeight(length);
  c->SetResolution(24);
  auto actor = makeActor(c, r, g, b);
  vtkNew<vtkTransform> t;
  t->Translate(0, 0, z0 + 0.5 * length);
  t->RotateX(90);
  actor->SetUserTransform(t);
  return actor;
}
}  // namespace

DrillActor::DrillActor()
    : assembly_(vtkSmartPointer<vtkAssembly>::New()), burrSource_(vtkSmartPointer<vtkSphereSource>::New()) {
  burrSource_->SetThetaResolution(32);
  burrSource_->SetPhiResolution(24);
  burr_ = makeActor(burrSource_, 0.78, 0.8, 0.84);
  setBurr(4.0, false);
  shaft_ = makeTube(kShaftRadius, 0.0, kShaftLength, 0.7, 0.72, 0.75);
  nose_ = makeTube(kNoseRadius, kShaftLength, kNoseLength, 0.35, 0.38, 0.42);
  assembly_->AddPart(burr_);
  assembly_->AddPart(shaft_);
  assembly_->AddPart(nose_);
  assembly_->PickableOff();
  assembly_->SetVisibility(0);
}

DrillActor::~DrillActor() = default;

vtkAssembly* DrillActor::prop() const { return assembly_; }

void DrillActor::setPose(const Vec3& tip, const Vec3& axisIn) {
  const double n = std::sqrt(axisIn[0] * axisIn[0] + axisIn[1] * axisIn[1] + axisIn[2] * axisIn[2]);
  const Vec3 a = n > 1e-12 ? Vec3{axisIn[0] / n, axisIn[1] / n, axisIn[2] / n} : Vec3{0, 0, 1};
  // Rotation taking +z onto a: about z x a by acos(a.z).
  const double angle = std::acos(std::max(-1.0, std::min(1.0, a[2]))) * 180.0 / 3.14159265358979323846;
  double rx = -a[1], ry = a[0];
  if (std::hypot(rx, ry) < 1e-9) { rx = 1; ry = 0; }
  vtkNew<vtkTransform> t;
  t->PostMultiply();
  t->RotateWXYZ(angle, rx, ry, 0.0);
  t->Translate(tip[0], tip[1], tip[2]);
  assembly_->SetUserTransform(t);
}

void DrillActor::setBurr(double diameterMm, bool diamond) {
  burrSource_->SetRadius(0.5 * diameterMm);
  diamond_ = diamond;
  setState(false, false);
}

void DrillActor::setState(bool running, bool warning) {
  double r = diamond_ ? 0.62 : 0.8, g = diamond_ ? 0.64 : 0.8, b = diamond_ ? 0.66 : 0.84;
  if (running) { r = std::min(1.0, r + 0.12); g = std::min(1.0, g + 0.12); b = std::min(1.0, b + 0.1); }
  if (warning) { r = 1.0; g *= 0.35; b *= 0.35; }
  burr_->GetProperty()->SetColor(r, g, b);
}

void DrillActor::setVisible(bool visible) { assembly_->SetVisibility(visible ? 1 : 0); }
bool DrillActor::visible() const { return assembly_->GetVisibility() != 0; }

void placeDrill(DrillActor& drill, VolumeScene& scene, const Vec3& tip, const Vec3& axis, double burrDiameterMm,
                bool diamond, bool running, bool warning) {
  drill.setBurr(burrDiameterMm, diamond);
  drill.setPose(tip, axis);
  drill.setState(running, warning);
  drill.setVisible(true);
  ToolShadow shadow;
  shadow.enabled = true;
  shadow.tip = tip;
  shadow.axis = axis;
  shadow.burrRadius = 0.5 * burrDiameterMm;
  shadow.shaftRadius = kShaftRadius;
  scene.setToolShadow(shadow);
}

void removeDrill(DrillActor& drill, VolumeScene& scene) {
  drill.setVisible(false);
  scene.setToolShadow(ToolShadow{});
}

}  // namespace fivrs
