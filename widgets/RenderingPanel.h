#pragma once
// The Rendering dock: a thin view on the 3D view's RenderSettings property (mode, CT preset and
// transfer function, smoothing method and N, shadows, lighting, sample distance, background,
// crop box). Every edit sets the property; the view re-renders and remembers it per data set.
#include <vector>

#include <QPointer>
#include <QWidget>

#include "render/RenderSettings.h"
#include "core/Property.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QSpinBox;

namespace fivrs {

class View3DWidget;

// Opacity curve of the CT transfer function over the image range, coloured by each point's
// colour. Drag a point to move it, click empty space to add one, right-click a point to remove
// it, double-click a point to pick its colour.
class TransferFunctionEditor : public QWidget {
  Q_OBJECT
 public:
  explicit TransferFunctionEditor(QWidget* parent = nullptr);
  void setPoints(const std::vector<TransferPoint>& points);
  const std::vector<TransferPoint>& points() const { return points_; }
  // Image values shown from left to right edge.
  void setRange(double lo, double hi);
  QSize sizeHint() const override { return {260, 110}; }

 signals:
  void pointsChanged(const std::vector<fivrs::TransferPoint>& points);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;

 private:
  QPointF toScreen(const TransferPoint& p) const;
  TransferPoint fromScreen(const QPointF& pos) const;
  int pointAt(const QPointF& pos) const;

  std::vector<TransferPoint> points_;
  double lo_ = -1024, hi_ = 3071;
  int dragging_ = -1;
};

class RenderingPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RenderingPanel(View3DWidget* view, QWidget* parent = nullptr);
  ~RenderingPanel() override;

 private:
  template <typename F> void edit(F&& change);
  void showSettings(const RenderSettings& s);
  void onDatasetChanged();

  QPointer<View3DWidget> view_;
  Subscription observer_;
  QComboBox* mode_ = nullptr;
  QComboBox* preset_ = nullptr;
  TransferFunctionEditor* transfer_ = nullptr;
  QSlider* overlay_ = nullptr;
  QComboBox* smoothingMethod_ = nullptr;
  QSpinBox* smoothingN_ = nullptr;
  QCheckBox* shadows_ = nullptr;
  QSlider* softness_ = nullptr;
  QComboBox* shadowMethod_ = nullptr;
  QComboBox* lighting_ = nullptr;
  QDoubleSpinBox* sampleDistance_ = nullptr;
  QComboBox* background_ = nullptr;
  QCheckBox* crop_ = nullptr;
  QDoubleSpinBox* cropBounds_[6] = {};
  QLabel* status_ = nullptr;
};

}  // namespace fivrs
