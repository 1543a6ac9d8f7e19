#pragma once
// One slice view (axial, coronal or sagittal) of the Document's active data set: a slider and a
// canvas. The slice shown is the one through the document's crosshair, so every view follows a
// click in any other. Wheel or slider scrolls, left click/drag moves the crosshair, right drag
// sets window/level, Ctrl+wheel zooms, middle drag pans.
#include <QImage>
#include <QWidget>
#include <functional>
#include <memory>
#include <vector>

#include "core/SliceImager.h"
#include "core/Property.h"

class QLabel;
class QSlider;

namespace fivrs {

class Document;
class SliceCanvas;

class SliceView : public QWidget {
  Q_OBJECT
 public:
  SliceView(Document* document, SliceOrientation orientation, QWidget* parent = nullptr);
  ~SliceView() override;

  SliceOrientation orientation() const { return orientation_; }
  int sliceIndex() const;   // along axes().normal, -1 without data
  int sliceCount() const;
  const SliceAxes& axes() const { return axes_; }
  void setSliceIndex(int slice);  // moves the crosshair along the view normal
  // A line of text across the top of the slice (critical-structure warnings); empty hides it.
  void setOverlayText(const QString& text);
  QString overlayText() const { return overlayText_; }

  // The slice pixels as last rendered (for tests and benchmarks).
  const SliceImage& sliceImage() const { return image_; }
  // The canvas, where clicks land and pixels are painted (for tests).
  QWidget* canvas() const;
  // Widget position of a voxel's centre, for tests that click on known voxels.
  QPointF canvasPositionOfVoxel(const Index3& ijk) const;

  // A left-button tool instead of moving the crosshair (the segment editor's brush): called with
  // the LPS centre of the voxel under the mouse on press, at each drag step and on release. With
  // diameterMm > 0 the brush's outline follows the cursor and the stroke is drawn as it goes.
  enum class ToolPhase { Press, Move, Release };
  struct Tool {
    std::function<void(const Vec3& lps, ToolPhase phase)> pointer;  // empty: the crosshair
    double diameterMm = 0.0;
  };
  void setTool(Tool tool);
  const Tool& tool() const { return tool_; }

 private:
  friend class SliceCanvas;
  void onDatasetChanged();
  void refresh();  // re-render the slice pixels, then repaint
  void syncSlider();
  QString readout(const Index3& ijk) const;

  Document* document_;
  SliceOrientation orientation_;
  SliceAxes axes_;
  SliceImage image_;
  int renderedSlice_ = -1;
  QString overlayText_;
  Tool tool_;
  QSlider* slider_ = nullptr;
  QLabel* title_ = nullptr;
  SliceCanvas* canvas_ = nullptr;
  // Last: destroyed first, so no observer runs on a half-destroyed view.
  std::vector<Subscription> subscriptions_;
};

}  // namespace fivrs
