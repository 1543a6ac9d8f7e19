#include "View3DHmd.h"

#include <vtkCoordinate.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include "VtkBridgeWidget.h"
#include "vtk_ext/HmdDistortionPass.h"

namespace fivrs {

View3DHmd::View3DHmd(VtkBridgeWidget* bridge, vtkRenderer* main, vtkRenderer* overlay,
                     vtkOrientationMarkerWidget* marker, vtkTextActor* overlayText)
    : bridge_(bridge), main_(main), overlay_(overlay), marker_(marker), text_(overlayText) {}

View3DHmd::~View3DHmd() = default;

HmdDistortionPass* View3DHmd::pass() const { return pass_; }

std::string View3DHmd::lastError() const { return profile_ && pass_ ? pass_->lastError() : std::string(); }

void View3DHmd::enable(const HeadsetProfile& profile) {
  if (!pass_) pass_ = vtkSmartPointer<HmdDistortionPass>::New();
  pass_->setProfile(profile);
  const bool entering = !profile_;
  profile_ = profile;
  if (!entering) return;
  // Each eye is rendered through the desktop's pass (the scene's shadow map, made per eye).
  desktopPass_ = main_->GetPass();
  pass_->setDelegate(desktopPass_);
  main_->SetPass(pass_);
  overlay_->SetDraw(0);
  marker_->SetEnabled(0);
  // The warning text moves into the eyes' renderer (2D props are drawn in each eye image), lower
  // than on the desktop: the top rows of an eye image are at the edge of the lens' field.
  overlay_->RemoveViewProp(text_);
  main_->AddViewProp(text_);
  double* at = text_->GetPositionCoordinate()->GetValue();
  textPosition_[0] = at[0];
  textPosition_[1] = at[1];
  text_->GetPositionCoordinate()->SetValue(0.5, 0.78);
}

void View3DHmd::disable() {
  if (!profile_) return;
  profile_.reset();
  // The eye framebuffers are window-sized textures: give them back now, in the view's context
  // (outside VTK's render, so QOpenGLWidget::makeCurrent is right). Removing the pass may release
  // it too, so that also happens with the context current. Never shown: no context, nothing to free.
  const bool haveContext = bridge_->context() != nullptr;
  if (haveContext) bridge_->makeCurrent();
  main_->SetPass(desktopPass_);
  desktopPass_ = nullptr;
  if (haveContext) {
    pass_->ReleaseGraphicsResources(bridge_->renderWindow());
    bridge_->doneCurrent();
  }
  main_->RemoveViewProp(text_);
  overlay_->AddViewProp(text_);
  text_->GetPositionCoordinate()->SetValue(textPosition_[0], textPosition_[1]);
  overlay_->SetDraw(1);
  marker_->SetEnabled(1);
  marker_->InteractiveOff();
}

}  // namespace fivrs
