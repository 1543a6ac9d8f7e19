#pragma once
// The 3D view: the current Dataset drawn by vtk_ext/VolumeScene (segments as smooth iso-surfaces,
// optionally over the CT, or CT volume rendering), a 3D crosshair at the navigation point, and an
// L/P/S orientation marker. World coordinates are LPS millimetres. How it draws is a
// RenderSettings property (the Rendering dock edits it), remembered per data set.
#include <memory>

#include <QImage>
#include <QWidget>

#include <vtkSmartPointer.h>

#include "core/Dataset.h"
#include "core/Property.h"
#include "render/RenderSettings.h"

class vtkAssembly;
class vtkObject;
class vtkOrientationMarkerWidget;
class vtkRenderer;
class vtkTextActor;

namespace fivrs {

class DrillActor;
struct HeadsetProfile;
class FrameMirror;
class HmdDistortionPass;
class View3DHmd;
class VolumeScene;
class VtkBridgeWidget;

class View3DWidget : public QWidget {
  Q_OBJECT
 public:
  explicit View3DWidget(QWidget* parent = nullptr);
  ~View3DWidget() override;

  // Shows a dataset (null: empty view). The camera is reset when the grid differs from the
  // previous dataset's, so reloading the same scan keeps the user's viewpoint.
  void setDataset(std::shared_ptr<const Dataset> dataset);
  std::shared_ptr<const Dataset> dataset() const;

  // Call after editing visible3D/opacity/colour of segments; schedules a repaint. No upload.
  void updateSegmentAppearance();

  // Voxels of the shown data set changed inside box (Document::voxelsChanged: drilling, replay):
  // repacks that box and uploads only it at the next frame.
  void updateVoxels(const fivrs::VoxelBox& box);

  // How the view draws. Setting it re-renders; with rememberSettings() on, the value is also
  // saved for the shown data set and restored when that data set is shown again.
  Property<RenderSettings>& renderSettings() { return settings_; }
  void setRememberSettings(bool remember) { remember_ = remember; }
  bool rememberSettings() const { return remember_; }
  // The QSettings key a data set's render settings are kept under (by source path and id).
  static QString settingsKey(const Dataset& dataset);

  // 3D Slicer's default view: from anterior (camera on -y), superior (+z) up, whole volume in view.
  void resetCamera();

  // Moves the crosshair to an LPS point and shows it. It is drawn on top of the volume so the
  // navigation point stays visible inside opaque anatomy.
  void setCrosshair(const Vec3& lps);
  void setCrosshairVisible(bool visible);
  bool crosshairVisible() const;

  // The drill (burr, shaft, handpiece) at an LPS pose, casting its shadow on the anatomy; hidden
  // until a drilling session shows it.
  void setDrill(const Vec3& tip, const Vec3& axis, double burrDiameterMm, bool diamond, bool running, bool warning);
  void hideDrill();
  bool drillVisible() const;
  // A line of text across the top of the view (critical-structure warnings); empty hides it.
  void setOverlayText(const QString& text);
  QString overlayText() const { return overlayText_; }

  // HMD output (View3DHmd.h): with a profile the view shows both eyes side by side, off-axis
  // stereo from the current camera (the head) and lens-distorted for that headset, the drill and
  // the overlay text in both eyes; the crosshair and orientation marker are hidden. Null returns
  // to the normal view. The profile is copied; calling again with another one switches to it.
  // The camera is not moved. grabRendered() returns the whole side-by-side distorted frame.
  void setHeadset(const HeadsetProfile* profileOrNull);
  const HeadsetProfile* headset() const;  // null when not in HMD mode
  // Why HMD frames currently fall back to the mono view (a clear one-line message); empty if fine.
  QString hmdError() const;
  HmdDistortionPass* hmdPass() const;  // null when not in HMD mode

  // Schedules a repaint (Qt coalesces them); the frame is done when frameRendered() arrives.
  void render();
  // Renders now and returns the frame (RGB32, device pixels).
  QImage grabRendered();
  // For the instructor's mirror, from a frameRendered() slot (the frame's context is current): what
  // the user sees, at most maxWidth pixels wide, without rendering again. In HMD mode the left eye
  // before the lens warp; otherwise the view. Null outside a frameRendered() slot.
  QImage captureMirror(int maxWidth);

  VtkBridgeWidget* bridge() const { return bridge_; }
  vtkRenderer* renderer() const;
  VolumeScene& scene() { return *scene_; }

 signals:
  void frameRendered();
  // After setDataset (the Rendering dock enables what the new data set can show).
  void datasetChanged();

 private:
  bool onChar(vtkObject*, unsigned long, void*);
  void onStartRender(vtkObject*, unsigned long, void*);
  void updateCrosshairGeometry();
  void applySettings(const RenderSettings& s);

  VtkBridgeWidget* bridge_ = nullptr;
  std::unique_ptr<VolumeScene> scene_;
  Property<RenderSettings> settings_;
  bool remember_ = true;
  bool restoring_ = false;  // applying a data set's saved settings: do not save them back
  vtkSmartPointer<vtkRenderer> renderer_;  // layer 0: background and volume
  vtkSmartPointer<vtkRenderer> overlay_;   // layer 1: crosshair, same camera, drawn on top
  vtkSmartPointer<vtkAssembly> crosshair_;
  vtkSmartPointer<vtkOrientationMarkerWidget> marker_;
  std::unique_ptr<DrillActor> drill_;
  vtkSmartPointer<vtkTextActor> overlayTextActor_;
  QString overlayText_;
  std::unique_ptr<View3DHmd> hmd_;
  std::unique_ptr<FrameMirror> mirror_;
  unsigned long charTag_ = 0, startTag_ = 0;
  Subscription settingsSubscription_;  // last: ends before the scene it updates
};

}  // namespace fivrs
