#pragma once
// The drill as the 3D view shows it: the burr (a sphere of the mounted diameter, fluted steel or
// diamond grey), its shaft and the handpiece nose along the drill axis. Meshes are built here in
// code (VTK sources), one actor the view adds once and moves every frame.
#include <vtkSmartPointer.h>

#include "core/ImageGeometry.h"

class vtkAssembly;
class vtkActor;
class vtkSphereSource;

namespace fivrs {

class DrillActor {
 public:
  DrillActor();
  ~DrillActor();

  vtkAssembly* prop() const;

  // tip: burr centre (LPS mm); axis: from the tip towards the handle.
  void setPose(const Vec3& tip, const Vec3& axis);
  void setBurr(double diameterMm, bool diamond);
  // Spinning (brighter) or stopped; red tint while a critical-structure warning is on.
  void setState(bool running, bool warning);
  void setVisible(bool visible);
  bool visible() const;

 private:
  vtkSmartPointer<vtkAssembly> assembly_;
  vtkSmartPointer<vtkSphereSource> burrSource_;
  vtkSmartPointer<vtkActor> burr_, shaft_, nose_;
  bool diamond_ = false;
};

class VolumeScene;
// Shows `drill` at a pose in `scene` the way every view does: the actor, and the analytic shadow
// it casts on the anatomy (View3DWidget, RecordingCameras). removeDrill hides both.
void placeDrill(DrillActor& drill, VolumeScene& scene, const Vec3& tip, const Vec3& axis, double burrDiameterMm,
                bool diamond, bool running, bool warning);
void removeDrill(DrillActor& drill, VolumeScene& scene);

}  // namespace fivrs
