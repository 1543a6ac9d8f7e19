#include "View3DWidget.h"

#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "vtk_ext/DrillActor.h"
#include "vtk_ext/IsoSurfaceShader.h"

#include <QCryptographicHash>
#include <QLayout>
#include <QSettings>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkAssembly.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellData.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>

#include "FrameMirror.h"
#include "View3DHmd.h"
#include "VtkBridgeWidget.h"
#include "vtk_ext/HmdDistortionPass.h"
#include "vtk_ext/VolumeScene.h"

namespace fivrs {

namespace {

// Three unit segments through the origin along L, P and S, coloured like the orientation marker's
// axes (x red, y green, z blue) over a wider dark copy, so they stand out on any segment colour.
// The assembly is moved and scaled as a whole; its parts render in the order added.
vtkSmartPointer<vtkAssembly> makeCrosshair() {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  const unsigned char rgb[3][3] = {{235, 60, 60}, {60, 225, 60}, {80, 120, 255}};
  for (int a = 0; a < 3; ++a) {
    double p[3] = {0, 0, 0};
    p[a] = -0.5;
    const vtkIdType first = points->InsertNextPoint(p);
    p[a] = 0.5;
    const vtkIdType second = points->InsertNextPoint(p);
    const vtkIdType ids[2] = {first, second};
    lines->InsertNextCell(2, ids);
    colors->InsertNextTypedTuple(rgb[a]);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetLines(lines);
  poly->GetCellData()->SetScalars(colors);
  auto assembly = vtkSmartPointer<vtkAssembly>::New();
  for (bool outline : {true, false}) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    mapper->SetScalarVisibility(outline ? 0 : 1);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.05, 0.05, 0.05);
    actor->GetProperty()->SetLineWidth(outline ? 6.0f : 3.0f);
    actor->GetProperty()->LightingOff();  // flat marker colours whatever the light
    actor->PickableOff();
    assembly->AddPart(actor);
  }
  assembly->PickableOff();
  assembly->SetVisibility(0);  // until the first setCrosshair
  return assembly;
}

bool validBounds(const std::array<double, 6>& b) { return b[0] <= b[1]; }

}  // namespace

View3DWidget::View3DWidget(QWidget* parent)
    : QWidget(parent),
      bridge_(new VtkBridgeWidget(this)),
      scene_(std::make_unique<VolumeScene>()),
      renderer_(vtkSmartPointer<vtkRenderer>::New()),
      overlay_(vtkSmartPointer<vtkRenderer>::New()),
      crosshair_(makeCrosshair()),
      marker_(vtkSmartPointer<vtkOrientationMarkerWidget>::New()),
      drill_(std::make_unique<DrillActor>()),
      overlayTextActor_(vtkSmartPointer<vtkTextActor>::New()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(bridge_);
  connect(bridge_, &VtkBridgeWidget::frameRendered, this, &View3DWidget::frameRendered);

  VolumeScene::applyBackground(renderer_, settings_.get().background);
  scene_->setSettings(settings_.get());
  renderer_->AddVolume(scene_->volume());
  renderer_->SetPass(scene_->shadowPass());
  settingsSubscription_ = settings_.observe([this](const RenderSettings& s) { applySettings(s); });

  // The overlay shares the camera and clears only depth, so the crosshair is never hidden by
  // the anatomy it points into. Not interactive: the styles must find the main renderer.
  overlay_->SetLayer(1);
  overlay_->InteractiveOff();
  overlay_->SetActiveCamera(renderer_->GetActiveCamera());
  overlay_->AddActor(crosshair_);
  // The drill is opaque geometry in the scene: the ray caster composites it by depth.
  renderer_->AddActor(drill_->prop());
  overlayTextActor_->SetInput("");
  overlayTextActor_->SetVisibility(0);
  overlayTextActor_->GetTextProperty()->SetFontSize(20);
  overlayTextActor_->GetTextProperty()->SetBold(1);
  overlayTextActor_->GetTextProperty()->SetColor(1.0, 0.25, 0.2);
  overlayTextActor_->GetTextProperty()->SetBackgroundColor(0, 0, 0);
  overlayTextActor_->GetTextProperty()->SetBackgroundOpacity(0.55);
  overlayTextActor_->GetTextProperty()->SetJustificationToCentered();
  overlayTextActor_->GetTextProperty()->SetVerticalJustificationToTop();
  overlayTextActor_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  overlayTextActor_->GetPositionCoordinate()->SetValue(0.5, 0.97);
  overlay_->AddViewProp(overlayTextActor_);

  vtkGenericOpenGLRenderWindow* window = bridge_->renderWindow();
  // 0: scene; 1: crosshair, and the orientation marker, which puts its own renderer in layer 1.
  window->SetNumberOfLayers(2);
  window->AddRenderer(renderer_);
  window->AddRenderer(overlay_);

  vtkGenericRenderWindowInteractor* iren = bridge_->interactor();
  vtkNew<vtkInteractorStyleTrackballCamera> style;  // rotate left, pan middle/shift, zoom right
  style->SetDefaultRenderer(renderer_);
  iren->SetInteractorStyle(style);
  // Ahead of the style (priority 0): VTK's default key bindings (q/e quit, 3 stereo, w
  // wireframe...) make no sense here; 'r' is ours because VTK's reset keeps the old direction.
  charTag_ = iren->AddObserver(vtkCommand::CharEvent, this, &View3DWidget::onChar, 10.0f);
  startTag_ = renderer_->AddObserver(vtkCommand::StartEvent, this, &View3DWidget::onStartRender);

  vtkNew<vtkAxesActor> axes;
  axes->SetXAxisLabelText("L");  // LPS world: +x is patient left, +y posterior, +z superior
  axes->SetYAxisLabelText("P");
  axes->SetZAxisLabelText("S");
  for (vtkCaptionActor2D* c : {axes->GetXAxisCaptionActor2D(), axes->GetYAxisCaptionActor2D(),
                               axes->GetZAxisCaptionActor2D()}) {
    c->GetCaptionTextProperty()->SetFontSize(14);
    c->GetCaptionTextProperty()->ShadowOff();
    c->GetCaptionTextProperty()->ItalicOff();
  }
  marker_->SetOrientationMarker(axes);
  marker_->SetInteractor(iren);
  marker_->SetDefaultRenderer(renderer_);  // the camera it follows
  marker_->SetViewport(0.0, 0.0, 0.2, 0.2);
  marker_->SetEnabled(1);
  marker_->InteractiveOff();
  hmd_ = std::make_unique<View3DHmd>(bridge_, renderer_, overlay_, marker_, overlayTextActor_);

  resetCamera();
}

View3DWidget::~View3DWidget() {
  bridge_->interactor()->RemoveObserver(charTag_);
  renderer_->RemoveObserver(startTag_);
  marker_->SetEnabled(0);
  marker_->SetInteractor(nullptr);
  // Free GL objects while the context exists, then detach the scene so that nothing that
  // points into the Dataset's voxels survives this widget inside the render window.
  bridge_->releaseGraphicsResources();
  bridge_->renderWindow()->RemoveRenderer(overlay_);
  bridge_->renderWindow()->RemoveRenderer(renderer_);
}

vtkRenderer* View3DWidget::renderer() const { return renderer_; }

std::shared_ptr<const Dataset> View3DWidget::dataset() const { return scene_->dataset(); }

QString View3DWidget::settingsKey(const Dataset& dataset) {
  // Source path and id name a data set across sessions (a DICOM folder holds several series).
  const QByteArray id = QByteArray::fromStdString(dataset.sourcePath + "\n" + dataset.id);
  return QStringLiteral("render3d/") +
         QString::fromLatin1(QCryptographicHash::hash(id, QCryptographicHash::Sha1).toHex());
}

void View3DWidget::setDataset(std::shared_ptr<const Dataset> dataset) {
  const auto previous = scene_->dataset();
  const bool sameGrid = previous && dataset && previous->image && dataset->image &&
                        previous->geometry().sameGrid(dataset->geometry());
  // Drop the old data set first: the settings below must not repack it for nothing.
  scene_->setDataset(nullptr);
  if (remember_ && dataset) {
    RenderSettings saved = settings_.get();
    const QVariant text = QSettings().value(settingsKey(*dataset));
    if (text.isValid() && fromJson(text.toString().toStdString(), &saved)) {
      restoring_ = true;
      settings_.set(saved);
      restoring_ = false;
    }
  }
  scene_->setDataset(std::move(dataset));
  updateCrosshairGeometry();
  if (!sameGrid) resetCamera();
  render();
  emit datasetChanged();
}

void View3DWidget::applySettings(const RenderSettings& s) {
  scene_->setSettings(s);
  VolumeScene::applyBackground(renderer_, s.background);
  if (remember_ && !restoring_ && scene_->dataset())
    QSettings().setValue(settingsKey(*scene_->dataset()), QString::fromStdString(toJson(s)));
  render();
}

void View3DWidget::updateSegmentAppearance() {
  scene_->updateSegmentAppearance();
  render();
}

void View3DWidget::updateVoxels(const VoxelBox& box) {
  scene_->updateVoxels(box);
  render();
}

void View3DWidget::resetCamera() {
  scene_->resetCamera(renderer_);  // the same default view as fivrs-cli render
  render();
}

void View3DWidget::setCrosshair(const Vec3& lps) {
  crosshair_->SetPosition(lps[0], lps[1], lps[2]);
  setCrosshairVisible(true);
}

void View3DWidget::setCrosshairVisible(bool visible) {
  crosshair_->SetVisibility(visible ? 1 : 0);
  render();
}

void View3DWidget::setDrill(const Vec3& tip, const Vec3& axis, double burrDiameterMm, bool diamond, bool running,
                            bool warning) {
  placeDrill(*drill_, *scene_, tip, axis, burrDiameterMm, diamond, running, warning);
  render();
}

void View3DWidget::hideDrill() {
  if (!drill_->visible()) return;
  removeDrill(*drill_, *scene_);
  render();
}

bool View3DWidget::drillVisible() const { return drill_->visible(); }

void View3DWidget::setOverlayText(const QString& text) {
  if (text == overlayText_) return;
  overlayText_ = text;
  overlayTextActor_->SetInput(text.toUtf8().constData());
  overlayTextActor_->SetVisibility(text.isEmpty() ? 0 : 1);
  render();
}

void View3DWidget::setHeadset(const HeadsetProfile* profile) {
  if (profile) hmd_->enable(*profile);
  else hmd_->disable();
  render();
}

const HeadsetProfile* View3DWidget::headset() const { return hmd_->profile(); }

QString View3DWidget::hmdError() const { return QString::fromStdString(hmd_->lastError()); }

HmdDistortionPass* View3DWidget::hmdPass() const { return hmd_->profile() ? hmd_->pass() : nullptr; }

bool View3DWidget::crosshairVisible() const { return crosshair_->GetVisibility() != 0; }

void View3DWidget::updateCrosshairGeometry() {
  // A tenth of the volume's diagonal: visible at the reset zoom, small enough not to hide much.
  const auto b = scene_->bounds();
  double size = 20.0;
  if (validBounds(b))
    size = 0.1 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                           (b[5] - b[4]) * (b[5] - b[4]));
  crosshair_->SetScale(std::max(size, 1.0));
}

void View3DWidget::render() { bridge_->update(); }

QImage View3DWidget::captureMirror(int maxWidth) {
  if (!mirror_) mirror_ = std::make_unique<FrameMirror>();
  int w = 0, h = 0;
  if (HmdDistortionPass* pass = hmdPass())
    if (const unsigned int eye = pass->eyeFramebuffer(0, &w, &h))
      return mirror_->capture(eye, w, h, maxWidth, bridge_->defaultFramebufferObject());
  const qreal dpr = bridge_->devicePixelRatioF();
  return mirror_->capture(bridge_->defaultFramebufferObject(), int(std::lround(bridge_->width() * dpr)),
                          int(std::lround(bridge_->height() * dpr)), maxWidth, bridge_->defaultFramebufferObject());
}

QImage View3DWidget::grabRendered() {
  // A hidden view has not laid out its child yet; the frame must have this widget's size.
  layout()->activate();
  return bridge_->grabRendered();
}

bool View3DWidget::onChar(vtkObject*, unsigned long, void*) {
  const char key = bridge_->interactor()->GetKeyCode();
  if (key == 'r' || key == 'R') resetCamera();
  return true;  // abort: the style never sees chars
}

void View3DWidget::onStartRender(vtkObject*, unsigned long, void*) {
  // The overlay renderer shares the camera but not the clipping range logic: include the
  // crosshair so it is not clipped when it lies outside the volume.
  std::array<double, 6> b = scene_->bounds();
  if (crosshair_->GetVisibility()) {
    double cb[6];
    crosshair_->GetBounds(cb);
    if (!validBounds(b)) std::copy(cb, cb + 6, b.begin());
    for (int a = 0; a < 3; ++a) {
      b[2 * a] = std::min(b[2 * a], cb[2 * a]);
      b[2 * a + 1] = std::max(b[2 * a + 1], cb[2 * a + 1]);
    }
  }
  if (validBounds(b)) renderer_->ResetCameraClippingRange(b.data());
}

}  // namespace fivrs
