#pragma once
// The 3D view: volume rendering of the current Dataset's segments (or of its CT bone when it has
// none), a 3D crosshair at the navigation point, and an L/P/S orientation marker. World
// coordinates are LPS millimetres.
#include <memory>

#include <QImage>
#include <QWidget>

#include <vtkSmartPointer.h>

#include "core/Dataset.h"

class vtkAssembly;
class vtkObject;
class vtkOrientationMarkerWidget;
class vtkRenderer;

namespace fivrs {

class LabelVolumeRenderer;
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

  // Call after editing visible3D/opacity/colour of segments; schedules a repaint.
  void updateSegmentAppearance();

  // 3D Slicer's default view: from anterior (camera on -y), superior (+z) up, whole volume in view.
  void resetCamera();

  // Moves the crosshair to an LPS point and shows it. It is drawn on top of the volume so the
  // navigation point stays visible inside opaque anatomy.
  void setCrosshair(const Vec3& lps);
  void setCrosshairVisible(bool visible);
  bool crosshairVisible() const;

  // Schedules a repaint (Qt coalesces them); the frame is done when frameRendered() arrives.
  void render();
  // Renders now and returns the frame (RGB32, device pixels).
  QImage grabRendered();

  VtkBridgeWidget* bridge() const { return bridge_; }
  vtkRenderer* renderer() const;
  LabelVolumeRenderer& volumeRenderer() { return *volume_; }

 signals:
  void frameRendered();

 private:
  bool onChar(vtkObject*, unsigned long, void*);
  void onStartRender(vtkObject*, unsigned long, void*);
  void updateCrosshairGeometry();

  VtkBridgeWidget* bridge_ = nullptr;
  std::unique_ptr<LabelVolumeRenderer> volume_;
  vtkSmartPointer<vtkRenderer> renderer_;  // layer 0: background and volume
  vtkSmartPointer<vtkRenderer> overlay_;   // layer 1: crosshair, same camera, drawn on top
  vtkSmartPointer<vtkAssembly> crosshair_;
  vtkSmartPointer<vtkOrientationMarkerWidget> marker_;
  unsigned long charTag_ = 0, startTag_ = 0;
};

}  // namespace fivrs
