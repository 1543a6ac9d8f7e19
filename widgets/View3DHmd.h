#pragma once
// The 3D view's HMD output mode (View3DWidget::setHeadset): installs vtk_ext/HmdDistortionPass on
// the view's main renderer, so the window shows both eyes side by side, lens-distorted, and sets
// the view up for it. What the main renderer holds (volume, drill, the overlay text) is drawn in
// both eyes; the crosshair's overlay renderer and the orientation marker (layer-1 renderers that
// would be drawn over the distorted frame) are hidden. The camera is left alone: it is the head.
#include <memory>
#include <optional>
#include <string>

#include <vtkRenderPass.h>
#include <vtkSmartPointer.h>

#include "render/HeadsetProfile.h"

class vtkOrientationMarkerWidget;
class vtkRenderer;
class vtkTextActor;

namespace fivrs {

class HmdDistortionPass;
class VtkBridgeWidget;

class View3DHmd {
 public:
  View3DHmd(VtkBridgeWidget* bridge, vtkRenderer* main, vtkRenderer* overlay, vtkOrientationMarkerWidget* marker,
            vtkTextActor* overlayText);
  ~View3DHmd();

  // Enters HMD mode with this profile, or changes the profile while in it.
  void enable(const HeadsetProfile& profile);
  // Back to the normal view; frees the eye framebuffers.
  void disable();

  const HeadsetProfile* profile() const { return profile_ ? &*profile_ : nullptr; }
  HmdDistortionPass* pass() const;
  // Why the last HMD frame fell back to the mono view; empty when fine or off.
  std::string lastError() const;

 private:
  VtkBridgeWidget* bridge_;
  vtkRenderer* main_;
  vtkRenderer* overlay_;
  vtkOrientationMarkerWidget* marker_;
  vtkTextActor* text_;
  vtkSmartPointer<HmdDistortionPass> pass_;
  vtkSmartPointer<vtkRenderPass> desktopPass_;  // the renderer's pass before (the shadow map's)
  std::optional<HeadsetProfile> profile_;
  double textPosition_[2] = {0.5, 0.97};
};

}  // namespace fivrs
