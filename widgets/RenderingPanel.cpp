#include "RenderingPanel.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <memory>

#include "View3DWidget.h"
#include "render/CtPresets.h"
#include "vtk_ext/VolumeScene.h"

namespace fivrs {

// ---- TransferFunctionEditor -------------------------------------------------------------------

namespace {
constexpr double kPickRadius = 7.0;  // px
QColor colorOf(const TransferPoint& p) { return QColor::fromRgbF(float(p.r), float(p.g), float(p.b)); }
}  // namespace

TransferFunctionEditor::TransferFunctionEditor(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(90);
  setMouseTracking(false);
  setToolTip(tr("Drag a point to move it, click to add one, right-click to remove, "
                "double-click to change its colour"));
}

void TransferFunctionEditor::setPoints(const std::vector<TransferPoint>& points) {
  points_ = points;
  std::stable_sort(points_.begin(), points_.end(),
                   [](const TransferPoint& a, const TransferPoint& b) { return a.value < b.value; });
  update();
}

void TransferFunctionEditor::setRange(double lo, double hi) {
  lo_ = lo;
  hi_ = hi > lo ? hi : lo + 1.0;
  update();
}

QPointF TransferFunctionEditor::toScreen(const TransferPoint& p) const {
  const QRectF r = QRectF(rect()).adjusted(4, 4, -4, -4);
  return {r.left() + (p.value - lo_) / (hi_ - lo_) * r.width(), r.bottom() - p.opacity * r.height()};
}

TransferPoint TransferFunctionEditor::fromScreen(const QPointF& pos) const {
  const QRectF r = QRectF(rect()).adjusted(4, 4, -4, -4);
  TransferPoint p = evaluateTransfer(points_, lo_ + (pos.x() - r.left()) / r.width() * (hi_ - lo_));
  p.value = std::clamp(lo_ + (pos.x() - r.left()) / r.width() * (hi_ - lo_), lo_, hi_);
  p.opacity = std::clamp((r.bottom() - pos.y()) / r.height(), 0.0, 1.0);
  return p;
}

int TransferFunctionEditor::pointAt(const QPointF& pos) const {
  for (int i = 0; i < int(points_.size()); ++i)
    if (QLineF(toScreen(points_[i]), pos).length() <= kPickRadius) return i;
  return -1;
}

void TransferFunctionEditor::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  if (points_.empty()) return;
  QPolygonF curve;
  for (const TransferPoint& tp : points_) curve << toScreen(tp);
  const double bottom = rect().bottom() - 4.0;
  // Fill under the curve with the colours it maps to.
  QLinearGradient gradient(QPointF(toScreen(points_.front()).x(), 0), QPointF(toScreen(points_.back()).x(), 0));
  const double span = std::max(points_.back().value - points_.front().value, 1e-9);
  for (const TransferPoint& tp : points_) gradient.setColorAt((tp.value - points_.front().value) / span, colorOf(tp));
  QPolygonF area = curve;
  area << QPointF(curve.back().x(), bottom) << QPointF(curve.front().x(), bottom);
  p.setPen(Qt::NoPen);
  p.setBrush(gradient);
  p.setOpacity(0.6);
  p.drawPolygon(area);
  p.setOpacity(1.0);
  p.setPen(QPen(palette().text().color(), 1.5));
  p.drawPolyline(curve);
  for (const TransferPoint& tp : points_) {
    p.setBrush(colorOf(tp));
    p.drawEllipse(toScreen(tp), 4.5, 4.5);
  }
  // The value range, so a user can tell HU from the position.
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.8);
  p.setFont(small);
  p.setPen(palette().placeholderText().color());
  const QRectF r = QRectF(rect()).adjusted(6, 4, -6, -4);
  p.drawText(r, Qt::AlignLeft | Qt::AlignBottom, QString::number(lo_, 'f', 0));
  p.drawText(r, Qt::AlignRight | Qt::AlignBottom, QString::number(hi_, 'f', 0));
}

void TransferFunctionEditor::mousePressEvent(QMouseEvent* e) {
  const int hit = pointAt(e->position());
  if (e->button() == Qt::RightButton) {
    if (hit >= 0 && points_.size() > 2) {
      points_.erase(points_.begin() + hit);
      update();
      emit pointsChanged(points_);
    }
    return;
  }
  if (e->button() != Qt::LeftButton) return;
  if (hit >= 0) {
    dragging_ = hit;
    return;
  }
  const TransferPoint added = fromScreen(e->position());
  const auto at = std::upper_bound(points_.begin(), points_.end(), added.value,
                                   [](double v, const TransferPoint& q) { return v < q.value; });
  dragging_ = int(points_.insert(at, added) - points_.begin());
  update();
  emit pointsChanged(points_);
}

void TransferFunctionEditor::mouseMoveEvent(QMouseEvent* e) {
  if (dragging_ < 0) return;
  TransferPoint moved = fromScreen(e->position());
  TransferPoint& p = points_[dragging_];
  // A point stays between its neighbours, so the order (and the curve) never folds back.
  const double lo = dragging_ > 0 ? points_[dragging_ - 1].value : lo_;
  const double hi = dragging_ + 1 < int(points_.size()) ? points_[dragging_ + 1].value : hi_;
  p.value = std::clamp(moved.value, lo, hi);
  p.opacity = moved.opacity;
  update();
  emit pointsChanged(points_);
}

void TransferFunctionEditor::mouseReleaseEvent(QMouseEvent*) { dragging_ = -1; }

void TransferFunctionEditor::mouseDoubleClickEvent(QMouseEvent* e) {
  const int hit = pointAt(e->position());
  if (hit < 0) return;
  const QColor c = QColorDialog::getColor(colorOf(points_[hit]), this, tr("Transfer function colour"));
  if (!c.isValid()) return;
  points_[hit].r = c.redF(), points_[hit].g = c.greenF(), points_[hit].b = c.blueF();
  update();
  emit pointsChanged(points_);
}

// ---- RenderingPanel ---------------------------------------------------------------------------

RenderingPanel::RenderingPanel(View3DWidget* view, QWidget* parent) : QWidget(parent), view_(view) {
  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  mode_ = new QComboBox;
  mode_->addItem(tr("Segments (smooth surfaces)"), int(RenderMode::Labels));
  mode_->addItem(tr("Segments over CT"), int(RenderMode::LabelsOverCt));
  mode_->addItem(tr("CT volume rendering"), int(RenderMode::Dvr));
  form->addRow(tr("Mode"), mode_);
  preset_ = new QComboBox;
  for (const CtPreset& p : ctPresets()) preset_->addItem(QString::fromStdString(p.label), QString::fromStdString(p.name));
  form->addRow(tr("CT preset"), preset_);
  transfer_ = new TransferFunctionEditor;
  form->addRow(transfer_);
  overlay_ = new QSlider(Qt::Horizontal);
  overlay_->setRange(0, 100);
  form->addRow(tr("CT over segments"), overlay_);
  smoothingMethod_ = new QComboBox;
  smoothingMethod_->addItem(tr("Fast (pre-blurred field)"), int(SmoothingMethod::Fast));
  smoothingMethod_->addItem(tr("FIVRS (N\u00b3 gradients per pixel)"), int(SmoothingMethod::Fivrs));
  smoothingN_ = new QSpinBox;
  smoothingN_->setRange(0, kMaxSmoothingN);
  smoothingN_->setSpecialValueText(tr("off"));
  smoothingN_->setToolTip(tr("Normals average an N x N x N neighbourhood; 0 switches smoothing off"));
  auto* smoothing = new QHBoxLayout;
  smoothing->addWidget(smoothingMethod_, 1);
  smoothing->addWidget(smoothingN_);
  form->addRow(tr("Smoothing"), smoothing);
  shadows_ = new QCheckBox(tr("Shadows"));
  softness_ = new QSlider(Qt::Horizontal);
  softness_->setRange(0, 100);
  softness_->setToolTip(tr("Shadow softness (penumbra width)"));
  shadowMethod_ = new QComboBox;
  shadowMethod_->addItem(tr("Shadow map (PCF)"), int(ShadowMethod::Map));
  shadowMethod_->addItem(tr("Ray-marched"), int(ShadowMethod::RayMarched));
  shadowMethod_->setToolTip(tr("Shadow map: rendered from the light each frame, softened by percentage-closer "
                               "filtering. Ray-marched: a ray towards the light from every lit point"));
  auto* shadowRow = new QHBoxLayout;
  shadowRow->addWidget(shadows_);
  shadowRow->addWidget(shadowMethod_);
  shadowRow->addWidget(softness_, 1);
  form->addRow(tr("Light"), shadowRow);
  lighting_ = new QComboBox;
  lighting_->addItem(tr("Phong"), int(Lighting::Phong));
  lighting_->addItem(tr("Matcap (studio clay)"), int(Lighting::Matcap));
  lighting_->addItem(tr("Lightmap (room light, fixed to the patient)"), int(Lighting::Lightmap));
  form->addRow(tr("Lighting"), lighting_);
  sampleDistance_ = new QDoubleSpinBox;
  sampleDistance_->setRange(0.0, 5.0);
  sampleDistance_->setDecimals(3);
  sampleDistance_->setSingleStep(0.025);
  sampleDistance_->setSuffix(tr(" mm"));
  sampleDistance_->setSpecialValueText(tr("auto (half a voxel)"));
  form->addRow(tr("Ray step"), sampleDistance_);
  background_ = new QComboBox;
  background_->addItem(tr("Gradient"), int(Background::Gradient));
  background_->addItem(tr("Black"), int(Background::Black));
  background_->addItem(tr("Grey"), int(Background::Grey));
  background_->addItem(tr("White"), int(Background::White));
  form->addRow(tr("Background"), background_);
  crop_ = new QCheckBox(tr("Crop box (kept part, % of each axis)"));
  form->addRow(crop_);
  auto* cropGrid = new QGridLayout;
  const char* axes[3] = {"I (L)", "J (P)", "K (S)"};
  for (int a = 0; a < 3; ++a) {
    cropGrid->addWidget(new QLabel(tr(axes[a])), a, 0);
    for (int e = 0; e < 2; ++e) {
      auto* box = new QDoubleSpinBox;
      box->setRange(0, 100);
      box->setDecimals(0);
      box->setSuffix(" %");
      cropBounds_[2 * a + e] = box;
      cropGrid->addWidget(box, a, 1 + e);
    }
  }
  form->addRow(cropGrid);
  auto* reset = new QPushButton(tr("Defaults"));
  reset->setToolTip(tr("Restore the default rendering for this data set"));
  status_ = new QLabel;
  status_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(reset, 0, Qt::AlignLeft);
  layout->addWidget(status_);
  layout->addStretch(1);

  auto comboEdit = [this](QComboBox* box, auto apply) {
    connect(box, qOverload<int>(&QComboBox::activated), this, [this, box, apply](int) {
      edit([&](RenderSettings& s) { apply(s, box->currentData()); });
    });
  };
  comboEdit(mode_, [](RenderSettings& s, const QVariant& v) { s.mode = RenderMode(v.toInt()); });
  comboEdit(preset_, [](RenderSettings& s, const QVariant& v) {
    s.preset = v.toString().toStdString();
    s.transfer.clear();  // a preset replaces the user's edit
  });
  comboEdit(smoothingMethod_, [](RenderSettings& s, const QVariant& v) { s.smoothingMethod = SmoothingMethod(v.toInt()); });
  comboEdit(lighting_, [](RenderSettings& s, const QVariant& v) { s.lighting = Lighting(v.toInt()); });
  comboEdit(shadowMethod_, [](RenderSettings& s, const QVariant& v) { s.shadowMethod = ShadowMethod(v.toInt()); });
  comboEdit(background_, [](RenderSettings& s, const QVariant& v) { s.background = Background(v.toInt()); });
  connect(transfer_, &TransferFunctionEditor::pointsChanged, this,
          [this](const std::vector<TransferPoint>& p) { edit([&](RenderSettings& s) { s.transfer = p; }); });
  connect(overlay_, &QSlider::valueChanged, this, [this](int v) { edit([&](RenderSettings& s) { s.ctOverlayOpacity = v / 100.0; }); });
  connect(smoothingN_, qOverload<int>(&QSpinBox::valueChanged), this, [this](int n) { edit([&](RenderSettings& s) { s.smoothingN = n; }); });
  connect(shadows_, &QCheckBox::toggled, this, [this](bool on) { edit([&](RenderSettings& s) { s.shadows = on; }); });
  connect(softness_, &QSlider::valueChanged, this, [this](int v) { edit([&](RenderSettings& s) { s.shadowSoftness = v / 100.0; }); });
  connect(sampleDistance_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double mm) { edit([&](RenderSettings& s) { s.sampleDistance = mm; }); });
  connect(crop_, &QCheckBox::toggled, this, [this](bool on) { edit([&](RenderSettings& s) { s.cropEnabled = on; }); });
  for (int i = 0; i < 6; ++i)
    connect(cropBounds_[i], qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this, i](double pct) { edit([&](RenderSettings& s) { s.crop[i] = pct / 100.0; }); });
  connect(reset, &QPushButton::clicked, this, [this] { edit([](RenderSettings& s) { s = RenderSettings{}; }); });

  if (view_) {
    observer_ = view_->renderSettings().observe([this](const RenderSettings& s) { showSettings(s); });
    connect(view_, &View3DWidget::datasetChanged, this, &RenderingPanel::onDatasetChanged);
    onDatasetChanged();
  }
}

RenderingPanel::~RenderingPanel() {
  observer_.reset();
}

template <typename F> void RenderingPanel::edit(F&& change) {
  if (!view_) return;
  RenderSettings s = view_->renderSettings().get();
  change(s);
  view_->renderSettings().set(s);
}

void RenderingPanel::onDatasetChanged() {
  if (!view_) return;
  const VolumeScene& scene = view_->scene();
  // Offer only what the data set can show: CT modes need an image of its own, labels segments.
  auto* model = qobject_cast<QStandardItemModel*>(mode_->model());
  const bool labels = scene.hasLabels(), ct = scene.hasIntensity();
  model->item(0)->setEnabled(labels);
  model->item(1)->setEnabled(labels && ct);
  model->item(2)->setEnabled(ct);
  transfer_->setRange(scene.field().empty() || !ct ? -1024.0 : scene.field().intensityLo(),
                      scene.field().empty() || !ct ? 3071.0 : scene.field().intensityHi());
  status_->setText(!scene.dataset() ? tr("No data set shown.")
                   : !ct ? tr("This data set has segments only: CT modes are not available.")
                   : !labels ? tr("This data set has no segments: it is shown as CT volume rendering.")
                             : QString());
  showSettings(view_->renderSettings().get());
}

void RenderingPanel::showSettings(const RenderSettings& s) {
  // Widgets follow the model without echoing edits back into it.
  const QList<QWidget*> all = findChildren<QWidget*>();
  std::vector<std::unique_ptr<QSignalBlocker>> blockers;
  for (QWidget* w : all) blockers.push_back(std::make_unique<QSignalBlocker>(w));
  auto select = [](QComboBox* box, const QVariant& v) { box->setCurrentIndex(std::max(0, box->findData(v))); };
  select(mode_, int(s.mode));
  select(preset_, QString::fromStdString(s.preset));
  for (int i = 0; i < preset_->count(); ++i)
    preset_->setItemText(i, QString::fromStdString(ctPresets()[i].label) +
                                (i == preset_->currentIndex() && !s.transfer.empty() ? tr(" (edited)") : QString()));
  transfer_->setPoints(effectiveTransfer(s));
  overlay_->setValue(int(std::lround(s.ctOverlayOpacity * 100)));
  select(smoothingMethod_, int(s.smoothingMethod));
  smoothingN_->setValue(s.smoothingN);
  shadows_->setChecked(s.shadows);
  softness_->setValue(int(std::lround(s.shadowSoftness * 100)));
  select(shadowMethod_, int(s.shadowMethod));
  select(lighting_, int(s.lighting));
  sampleDistance_->setValue(std::max(0.0, s.sampleDistance));
  select(background_, int(s.background));
  crop_->setChecked(s.cropEnabled);
  for (int i = 0; i < 6; ++i) {
    cropBounds_[i]->setValue(s.crop[i] * 100.0);
    cropBounds_[i]->setEnabled(s.cropEnabled);
  }
  const bool dvrish = s.mode != RenderMode::Labels;
  preset_->setEnabled(dvrish);
  transfer_->setEnabled(dvrish);
  overlay_->setEnabled(s.mode == RenderMode::LabelsOverCt);
  softness_->setEnabled(s.shadows);
  shadowMethod_->setEnabled(s.shadows);
}

}  // namespace fivrs
