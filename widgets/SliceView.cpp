#include "SliceView.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPointer>
#include <QSlider>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "model/Document.h"

namespace fivrs {

// The painted part of a slice view: the slice image fitted with its physical aspect, the
// crosshair, orientation letters and the voxel readout.
class SliceCanvas : public QWidget {
 public:
  explicit SliceCanvas(SliceView* view) : QWidget(view), view_(view) {
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(120, 120);
    setAttribute(Qt::WA_OpaquePaintEvent);
  }

  // Where the slice image lands in widget coordinates (aspect kept, then zoom and pan).
  QRectF imageRect() const {
    const SliceImage& img = view_->image_;
    if (img.width <= 0 || img.height <= 0) return {};
    const double wMm = img.width * img.pixelWidthMm, hMm = img.height * img.pixelHeightMm;
    const double scale = std::min(width() / wMm, height() / hMm) * zoom_;
    const QSizeF size(wMm * scale, hMm * scale);
    const QPointF topLeft((width() - size.width()) / 2 + pan_.x(), (height() - size.height()) / 2 + pan_.y());
    return {topLeft, size};
  }

  // Slice pixel under a widget position (may be outside the image).
  QPointF toPixel(const QPointF& p) const {
    const QRectF r = imageRect();
    const SliceImage& img = view_->image_;
    if (r.isEmpty()) return {-1, -1};
    return {(p.x() - r.left()) / r.width() * img.width, (p.y() - r.top()) / r.height() * img.height};
  }
  QPointF fromPixel(const QPointF& px) const {
    const QRectF r = imageRect();
    const SliceImage& img = view_->image_;
    if (r.isEmpty()) return {};
    return {r.left() + px.x() / img.width * r.width(), r.top() + px.y() / img.height * r.height()};
  }

  bool voxelAt(const QPointF& pos, Index3* ijk) const {
    auto d = view_->document_->activeDataset();
    const int slice = view_->sliceIndex();
    if (!d || slice < 0) return false;
    const QPointF px = toPixel(pos);
    const int x = static_cast<int>(std::floor(px.x())), y = static_cast<int>(std::floor(px.y()));
    if (x < 0 || y < 0 || x >= view_->image_.width || y >= view_->image_.height) return false;
    *ijk = view_->axes_.voxelAt(d->geometry(), x, y, slice);
    return true;
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.fillRect(rect(), Qt::black);
    const SliceImage& img = view_->image_;
    auto d = view_->document_->activeDataset();
    if (!d || img.argb.empty()) {
      p.setPen(Qt::gray);
      p.drawText(rect(), Qt::AlignCenter, tr("No data: File > Open, or File > Open demo"));
      return;
    }
    const QImage q(reinterpret_cast<const uchar*>(img.argb.data()), img.width, img.height,
                   img.width * 4, QImage::Format_ARGB32);
    const QRectF target = imageRect();
    p.setRenderHint(QPainter::SmoothPixmapTransform, false);  // voxels stay crisp
    p.drawImage(target, q);

    // Crosshair through the document's point, in pixel centres.
    const ImageGeometry& g = d->geometry();
    const Vec3 f = g.physicalToIndex(view_->document_->crosshair.get());
    const Index3 ijk{int(std::lround(f[0])), int(std::lround(f[1])), int(std::lround(f[2]))};
    int cx, cy, cs;
    view_->axes_.pixelOf(g, ijk, &cx, &cy, &cs);
    const QPointF c = fromPixel(QPointF(cx + 0.5, cy + 0.5));
    p.setPen(QPen(QColor(255, 200, 40, 200), 1));
    const double gap = 6;
    p.drawLine(QPointF(target.left(), c.y()), QPointF(c.x() - gap, c.y()));
    p.drawLine(QPointF(c.x() + gap, c.y()), QPointF(target.right(), c.y()));
    p.drawLine(QPointF(c.x(), target.top()), QPointF(c.x(), c.y() - gap));
    p.drawLine(QPointF(c.x(), c.y() + gap), QPointF(c.x(), target.bottom()));

    // Patient directions at the edges, as radiologists read them.
    static const char* kLetters[3][4] = {{"R", "L", "A", "P"}, {"R", "L", "S", "I"}, {"A", "P", "S", "I"}};
    const auto& L = kLetters[static_cast<int>(view_->orientation_)];
    p.setPen(QColor(230, 230, 120));
    QFont font = p.font();
    font.setBold(true);
    p.setFont(font);
    const QRect r = rect().adjusted(4, 2, -4, -2);
    p.drawText(r, Qt::AlignLeft | Qt::AlignVCenter, L[0]);
    p.drawText(r, Qt::AlignRight | Qt::AlignVCenter, L[1]);
    p.drawText(r, Qt::AlignTop | Qt::AlignHCenter, L[2]);
    p.drawText(r, Qt::AlignBottom | Qt::AlignHCenter, L[3]);

    font.setBold(false);
    p.setFont(font);
    p.setPen(QColor(220, 220, 220));
    Index3 probe;
    const QString text = hovering_ && voxelAt(hoverPos_, &probe) ? view_->readout(probe) : view_->readout(ijk);
    p.drawText(rect().adjusted(6, 0, -6, -18), Qt::AlignLeft | Qt::AlignBottom, text);
    if (view_->tool_.pointer && view_->tool_.diameterMm > 0) {
      // The brush: its stroke so far, and its outline under the cursor, at its size in mm.
      const double radius = 0.5 * view_->tool_.diameterMm * pixelsPerMm();
      p.setRenderHint(QPainter::Antialiasing);
      p.setPen(Qt::NoPen);
      p.setBrush(QColor(255, 220, 0, 90));
      for (const QPointF& point : stroke_) p.drawEllipse(point, radius, radius);
      if (hovering_) {
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(QColor(255, 220, 0), 1.5));
        p.drawEllipse(hoverPos_, radius, radius);
      }
    }
    if (!view_->overlayText_.isEmpty()) {
      // A drilling warning, where the trainee is looking.
      font.setBold(true);
      p.setFont(font);
      const QRect box = p.fontMetrics().boundingRect(view_->overlayText_).adjusted(-8, -4, 8, 4);
      const QRect at(QPoint((width() - box.width()) / 2, 22), box.size());
      p.fillRect(at, QColor(192, 57, 43, 220));
      p.setPen(Qt::white);
      p.drawText(at, Qt::AlignCenter, view_->overlayText_);
    }
  }

  void mousePressEvent(QMouseEvent* e) override {
    lastPos_ = e->position();
    if (e->button() == Qt::LeftButton && view_->tool_.pointer) {
      stroke_.clear();
      toolEvent(e->position(), SliceView::ToolPhase::Press);
    } else if (e->button() == Qt::LeftButton) {
      moveCrosshairTo(e->position());
    }
  }
  void mouseReleaseEvent(QMouseEvent* e) override {
    if (e->button() == Qt::LeftButton && view_->tool_.pointer) {
      toolEvent(e->position(), SliceView::ToolPhase::Release);
      stroke_.clear();
      update();
    }
  }
  void mouseMoveEvent(QMouseEvent* e) override {
    const QPointF delta = e->position() - lastPos_;
    lastPos_ = e->position();
    hovering_ = true;
    hoverPos_ = e->position();
    if ((e->buttons() & Qt::LeftButton) && view_->tool_.pointer) {
      toolEvent(e->position(), SliceView::ToolPhase::Move);
    } else if (e->buttons() & Qt::LeftButton) {
      moveCrosshairTo(e->position());
    } else if (e->buttons() & Qt::RightButton) {
      // Horizontal drag widens the window, vertical drag raises the level (Slicer's gesture).
      WindowLevel wl = view_->document_->sliceDisplay.windowLevel.get();
      wl.window = std::max(1.0, wl.window * std::exp(delta.x() * 0.005));
      wl.level -= delta.y() * wl.window * 0.002;
      view_->document_->sliceDisplay.windowLevel.set(wl);
    } else if (e->buttons() & Qt::MiddleButton) {
      pan_ += delta;
      update();
    } else {
      update();  // readout follows the mouse
    }
  }
  void leaveEvent(QEvent*) override {
    hovering_ = false;
    update();
  }
  void wheelEvent(QWheelEvent* e) override {
    const int steps = e->angleDelta().y() / 120;
    if (steps == 0) return;
    if (e->modifiers() & Qt::ControlModifier) {
      zoom_ = std::clamp(zoom_ * std::pow(1.2, steps), 0.2, 40.0);
      update();
    } else {
      view_->setSliceIndex(view_->sliceIndex() + steps);
    }
    e->accept();
  }
  void keyPressEvent(QKeyEvent* e) override {
    const int page = std::max(1, view_->sliceCount() / 10);
    switch (e->key()) {
      case Qt::Key_Up: view_->setSliceIndex(view_->sliceIndex() + 1); break;
      case Qt::Key_Down: view_->setSliceIndex(view_->sliceIndex() - 1); break;
      case Qt::Key_PageUp: view_->setSliceIndex(view_->sliceIndex() + page); break;
      case Qt::Key_PageDown: view_->setSliceIndex(view_->sliceIndex() - page); break;
      case Qt::Key_R: zoom_ = 1.0; pan_ = {}; update(); break;
      default: QWidget::keyPressEvent(e);
    }
  }

 private:
  // The tool's event at a widget position (outside the image: nothing, except a release, which
  // always ends the stroke where it last was inside).
  void toolEvent(const QPointF& pos, SliceView::ToolPhase phase) {
    auto d = view_->document_->activeDataset();
    Index3 ijk;
    if (d && voxelAt(pos, &ijk)) {
      lastToolLps_ = d->geometry().indexToPhysical({double(ijk[0]), double(ijk[1]), double(ijk[2])});
      stroke_.push_back(pos);
    } else if (phase != SliceView::ToolPhase::Release || stroke_.empty()) {
      return;
    }
    view_->tool_.pointer(lastToolLps_, phase);
    update();
  }
  // Screen pixels per millimetre on the slice.
  double pixelsPerMm() const {
    const SliceImage& img = view_->image_;
    return img.width > 0 ? imageRect().width() / (img.width * img.pixelWidthMm) : 0.0;
  }

  void moveCrosshairTo(const QPointF& pos) {
    auto d = view_->document_->activeDataset();
    Index3 ijk;
    if (!d || !voxelAt(pos, &ijk)) return;
    view_->document_->crosshair.set(d->geometry().indexToPhysical({double(ijk[0]), double(ijk[1]), double(ijk[2])}));
  }

  SliceView* view_;
  std::vector<QPointF> stroke_;  // the tool's points of the stroke in progress (widget coordinates)
  Vec3 lastToolLps_{0, 0, 0};
  double zoom_ = 1.0;
  QPointF pan_;
  QPointF lastPos_, hoverPos_;
  bool hovering_ = false;
};

SliceView::SliceView(Document* document, SliceOrientation orientation, QWidget* parent)
    : QWidget(parent), document_(document), orientation_(orientation) {
  setObjectName(QString("slice-%1").arg(orientationName(orientation)).toLower());
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  // A coloured title bar per orientation, as in 3D Slicer (red axial, green coronal, yellow sagittal).
  static const QColor kBarColours[3] = {QColor(0xc0, 0x39, 0x2b), QColor(0x27, 0x8e, 0x50), QColor(0xc9, 0xa2, 0x0c)};
  auto* barWidget = new QWidget(this);
  barWidget->setAutoFillBackground(true);
  QPalette pal = barWidget->palette();
  pal.setColor(QPalette::Window, kBarColours[static_cast<int>(orientation)]);
  pal.setColor(QPalette::WindowText, Qt::white);
  barWidget->setPalette(pal);
  auto* bar = new QHBoxLayout(barWidget);
  bar->setContentsMargins(4, 1, 4, 1);
  title_ = new QLabel(barWidget);
  QFont bold = title_->font();
  bold.setBold(true);
  title_->setFont(bold);
  title_->setMinimumWidth(title_->fontMetrics().horizontalAdvance("Sagittal  888/888"));
  slider_ = new QSlider(Qt::Horizontal, barWidget);
  slider_->setToolTip(tr("Slice (mouse wheel, Up/Down, PageUp/PageDown)"));
  bar->addWidget(title_);
  bar->addWidget(slider_, 1);
  layout->addWidget(barWidget);
  canvas_ = new SliceCanvas(this);
  layout->addWidget(canvas_, 1);

  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    setSliceIndex(axes_.flipNormal ? sliceCount() - 1 - v : v);
  });
  connect(document_, &Document::activeDatasetChanged, this, &SliceView::onDatasetChanged);
  connect(document_, &Document::segmentChanged, this, [this] { refresh(); });
  connect(document_, &Document::segmentationReplaced, this, [this] { refresh(); });
  // Drilling: redraw when the carved box crosses the shown slice.
  connect(document_, &Document::voxelsChanged, this, [this](const VoxelBox& box) {
    const int slice = sliceIndex();
    if (slice >= box.lo[axes_.normal] && slice <= box.hi[axes_.normal]) refresh();
  });
  // The subscriptions end with the view (its members).
  subscriptions_.push_back(document_->crosshair.observe([this](const Vec3&) {
    if (sliceIndex() != renderedSlice_) refresh();
    else canvas_->update();
    syncSlider();
  }));
  auto redraw = [this](const auto&) { refresh(); };
  subscriptions_.push_back(document_->sliceDisplay.windowLevel.observe(redraw));
  subscriptions_.push_back(document_->sliceDisplay.overlayFill.observe(redraw));
  subscriptions_.push_back(document_->sliceDisplay.overlayOutline.observe(redraw));
  subscriptions_.push_back(document_->sliceDisplay.overlayOpacity.observe(redraw));
  onDatasetChanged();
}

SliceView::~SliceView() = default;

QWidget* SliceView::canvas() const { return canvas_; }

int SliceView::sliceCount() const {
  auto d = document_->activeDataset();
  return d ? axes_.sliceCount(d->geometry()) : 0;
}

int SliceView::sliceIndex() const {
  auto d = document_->activeDataset();
  if (!d) return -1;
  const Vec3 f = d->geometry().physicalToIndex(document_->crosshair.get());
  return std::clamp(static_cast<int>(std::lround(f[axes_.normal])), 0, sliceCount() - 1);
}

void SliceView::setOverlayText(const QString& text) {
  if (text == overlayText_) return;
  overlayText_ = text;
  canvas_->update();
}

void SliceView::setSliceIndex(int slice) {
  auto d = document_->activeDataset();
  if (!d) return;
  slice = std::clamp(slice, 0, sliceCount() - 1);
  Vec3 f = d->geometry().physicalToIndex(document_->crosshair.get());
  f[axes_.normal] = slice;
  document_->crosshair.set(d->geometry().indexToPhysical(f));
}

void SliceView::onDatasetChanged() {
  auto d = document_->activeDataset();
  if (d) axes_ = SliceAxes::forOrientation(orientation_, d->geometry());
  {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, std::max(0, sliceCount() - 1));
    slider_->setEnabled(d != nullptr);
  }
  refresh();
}

void SliceView::refresh() {
  auto d = document_->activeDataset();
  if (!d) {
    image_ = SliceImage{};
    renderedSlice_ = -1;
  } else {
    renderedSlice_ = sliceIndex();
    image_ = SliceImager::render(*d, axes_, renderedSlice_, document_->sliceDisplay);
  }
  syncSlider();
  canvas_->update();
}

void SliceView::syncSlider() {
  const int n = sliceCount();
  const int s = sliceIndex();
  const QSignalBlocker block(slider_);
  slider_->setValue(axes_.flipNormal ? n - 1 - s : s);
  title_->setText(n > 0 ? QString("%1  %2/%3").arg(tr(orientationName(orientation_))).arg(s + 1).arg(n)
                        : tr(orientationName(orientation_)));
}

QString SliceView::readout(const Index3& ijk) const {
  auto d = document_->activeDataset();
  if (!d || !d->geometry().contains(ijk)) return {};
  const ImageGeometry& g = d->geometry();
  const Vec3 lps = g.indexToPhysical({double(ijk[0]), double(ijk[1]), double(ijk[2])});
  QString text = QString("(%1, %2, %3)  L %4  P %5  S %6 mm  value %7")
                     .arg(ijk[0]).arg(ijk[1]).arg(ijk[2])
                     .arg(lps[0], 0, 'f', 1).arg(lps[1], 0, 'f', 1).arg(lps[2], 0, 'f', 1)
                     .arg(d->image->valueAt(ijk[0], ijk[1], ijk[2]), 0, 'g', 6);
  if (d->segmentation && d->segmentation->geometry().sameGrid(g)) {
    const std::size_t n = g.linearIndex(ijk[0], ijk[1], ijk[2]);
    for (int l = 0; l < d->segmentation->layerCount(); ++l) {
      const int label = d->segmentation->layer(l).data<uint8_t>()[n];
      const int s = label ? d->segmentation->findSegment(l, label) : -1;
      if (s >= 0) text += "  " + QString::fromStdString(d->segmentation->segments()[std::size_t(s)].name);
    }
  }
  return text;
}

void SliceView::setTool(Tool tool) {
  tool_ = std::move(tool);
  if (canvas_) {
    canvas_->setCursor(tool_.pointer ? Qt::CrossCursor : Qt::ArrowCursor);
    canvas_->update();
  }
}

QPointF SliceView::canvasPositionOfVoxel(const Index3& ijk) const {
  auto d = document_->activeDataset();
  if (!d) return {};
  int x, y, s;
  axes_.pixelOf(d->geometry(), ijk, &x, &y, &s);
  return canvas_->fromPixel(QPointF(x + 0.5, y + 0.5));
}

}  // namespace fivrs
