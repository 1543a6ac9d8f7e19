#include "SegmentEditorPanel.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QStackedWidget>
#include <QVBoxLayout>

#include "SegmentEditorModel.h"
#include "editor/FillBetweenSlicesEffect.h"
#include "editor/IslandsEffect.h"
#include "editor/LogicalEffect.h"
#include "editor/MarginEffect.h"
#include "editor/SmoothingEffect.h"
#include "editor/ThresholdEffect.h"

namespace fivrs {

namespace {

// None first: a click in a slice view moves the crosshair until the user picks an effect.
enum Effect { None, Paint, Erase, Threshold, Islands, Margin, Smoothing, Logical, FillBetween };

QColor qcolor(const Color& c) { return QColor::fromRgbF(float(c.r), float(c.g), float(c.b)); }

QDoubleSpinBox* spin(QWidget* parent, const char* name, double lo, double hi, double value, double step, const QString& suffix) {
  auto* s = new QDoubleSpinBox(parent);
  s->setObjectName(name);
  s->setRange(lo, hi);
  s->setDecimals(step < 1 ? 2 : 0);
  s->setSingleStep(step);
  s->setValue(value);
  s->setSuffix(suffix);
  return s;
}

QComboBox* combo(QWidget* parent, const char* name, const QStringList& items) {
  auto* c = new QComboBox(parent);
  c->setObjectName(name);
  c->addItems(items);
  return c;
}

}  // namespace

SegmentEditorPanel::SegmentEditorPanel(SegmentEditorModel* model, QWidget* parent) : QWidget(parent), model_(model) {
  target_ = new QLabel(this);
  target_->setWordWrap(true);
  create_ = new QPushButton(tr("Create segmentation"), this);
  connect(create_, &QPushButton::clicked, this, [this] {
    QString error;
    if (!model_->createSegmentation(&error)) status_->setText(error);
    else model_->addSegment();
  });

  segments_ = new QListWidget(this);
  segments_->setMinimumHeight(90);
  connect(segments_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (!refreshing_) model_->select(row);
  });
  connect(segments_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    if (!refreshing_) model_->renameSegment(segments_->row(item), item->text());
  });
  auto* add = new QPushButton(tr("Add"), this);
  auto* remove = new QPushButton(tr("Remove"), this);
  auto* colour = new QPushButton(tr("Colour..."), this);
  connect(add, &QPushButton::clicked, this, [this] { model_->addSegment(); });
  connect(remove, &QPushButton::clicked, this, [this] { model_->removeSelected(); });
  connect(colour, &QPushButton::clicked, this, [this] {
    const int s = model_->selected();
    if (s < 0) return;
    const QColor c = QColorDialog::getColor(qcolor(model_->segmentColor(s)), this, tr("Segment colour"));
    if (c.isValid()) model_->recolourSegment(s, {c.redF(), c.greenF(), c.blueF()});
  });
  auto* segmentButtons = new QHBoxLayout;
  segmentButtons->addWidget(add);
  segmentButtons->addWidget(remove);
  segmentButtons->addWidget(colour);

  effect_ = combo(this, "effect",
                  {tr("None (navigate)"), tr("Paint"), tr("Erase"), tr("Threshold"), tr("Islands"), tr("Margin"), tr("Smoothing"),
                   tr("Logical operators"), tr("Fill between slices")});
  connect(effect_, &QComboBox::currentIndexChanged, this, &SegmentEditorPanel::onEffectChanged);
  parameters_ = qobject_cast<QStackedWidget*>(buildParameters());
  overwrite_ = new QCheckBox(tr("Overwrite other segments"), this);
  overwrite_->setChecked(true);
  overwrite_->setToolTip(tr("On: the edited segment takes voxels from the others (3D Slicer's default). "
                            "Off: it only takes voxels no other segment holds."));
  connect(overwrite_, &QCheckBox::toggled, this, [this](bool on) {
    model_->setOverwriteMode(on ? editor::OverwriteMode::All : editor::OverwriteMode::None);
  });

  apply_ = new QPushButton(tr("Apply"), this);
  cancel_ = new QPushButton(tr("Cancel"), this);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  progress_->setVisible(false);
  connect(apply_, &QPushButton::clicked, this, [this] {
    QString error;
    std::shared_ptr<const editor::Effect> effect;
    try {
      const int e = effect_->currentIndex();
      if (e == Threshold) effect = std::make_shared<editor::ThresholdEffect>(number("low")->value(), number("high")->value());
      else if (e == Islands) {
        const int mode = choice("islands")->currentIndex();
        effect = std::make_shared<editor::IslandsEffect>(
            mode == 0 ? editor::IslandsMode::KeepLargest : mode == 1 ? editor::IslandsMode::RemoveSmaller : editor::IslandsMode::Split,
            number("min-mm3")->value());
      } else if (e == Margin) effect = std::make_shared<editor::MarginEffect>(number("margin")->value());
      else if (e == Smoothing) {
        const int m = choice("smoothing")->currentIndex();
        effect = std::make_shared<editor::SmoothingEffect>(
            m == 0 ? editor::SmoothingMethod::Median : m == 1 ? editor::SmoothingMethod::Opening : editor::SmoothingMethod::Closing,
            number("kernel")->value());
      } else if (e == Logical) {
        const int op = choice("logical")->currentIndex();
        const editor::LogicalOperation ops[] = {editor::LogicalOperation::Copy, editor::LogicalOperation::Add,
                                                editor::LogicalOperation::Subtract, editor::LogicalOperation::Intersect};
        effect = std::make_shared<editor::LogicalEffect>(ops[op], choice("other")->currentText().toStdString());
      } else if (e == FillBetween) effect = std::make_shared<editor::FillBetweenSlicesEffect>();
    } catch (const std::exception& ex) {
      status_->setText(QString::fromStdString(ex.what()));
      return;
    }
    if (!effect) return;
    if (!model_->applyEffect(effect, &error)) status_->setText(error);
    else status_->setText(tr("Working..."));
  });
  connect(cancel_, &QPushButton::clicked, model_, &SegmentEditorModel::cancel);
  auto* applyRow = new QHBoxLayout;
  applyRow->addWidget(apply_);
  applyRow->addWidget(cancel_);
  applyRow->addWidget(progress_, 1);

  undo_ = new QPushButton(tr("Undo"), this);
  redo_ = new QPushButton(tr("Redo"), this);
  auto* save = new QPushButton(tr("Save..."), this);
  save->setToolTip(tr("Save the segmentation as a .seg.nrrd, as 3D Slicer writes it"));
  connect(undo_, &QPushButton::clicked, model_, &SegmentEditorModel::undo);
  connect(redo_, &QPushButton::clicked, model_, &SegmentEditorModel::redo);
  connect(save, &QPushButton::clicked, this, &SegmentEditorPanel::saveRequested);
  auto* historyRow = new QHBoxLayout;
  historyRow->addWidget(undo_);
  historyRow->addWidget(redo_);
  historyRow->addStretch(1);
  historyRow->addWidget(save);

  status_ = new QLabel(this);
  status_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(target_);
  layout->addWidget(create_);
  layout->addWidget(segments_, 1);
  layout->addLayout(segmentButtons);
  auto* effectRow = new QFormLayout;
  effectRow->addRow(tr("Effect"), effect_);
  layout->addLayout(effectRow);
  layout->addWidget(parameters_);
  layout->addWidget(overwrite_);
  layout->addLayout(applyRow);
  layout->addLayout(historyRow);
  layout->addWidget(status_);

  connect(model_, &SegmentEditorModel::changed, this, &SegmentEditorPanel::refresh);
  connect(model_, &SegmentEditorModel::progress, this, [this](double f) {
    progress_->setVisible(true);
    progress_->setValue(int(f * 1000));
  });
  connect(model_, &SegmentEditorModel::finished, this, [this](bool, const QString& message) {
    progress_->setVisible(false);
    status_->setText(message);
    refresh();
  });
  refresh();
}

QWidget* SegmentEditorPanel::buildParameters() {
  auto* stack = new QStackedWidget(this);
  auto page = [stack](QFormLayout** form) {
    auto* w = new QWidget(stack);
    *form = new QFormLayout(w);
    (*form)->setContentsMargins(0, 0, 0, 0);
    stack->addWidget(w);
  };
  QFormLayout* f = nullptr;
  page(&f);
  f->addRow(new QLabel(tr("Pick an effect; until then the slice views navigate."), stack));
  page(&f);  // Paint and Erase share the brush page
  auto* diameter = spin(stack, "diameter", 0.1, 50.0, model_->brushDiameterMm(), 0.5, tr(" mm"));
  connect(diameter, &QDoubleSpinBox::valueChanged, this, [this](double mm) {
    model_->setBrushDiameterMm(mm);
    emit brushChanged(brushActive(), mm);
  });
  f->addRow(tr("Brush diameter"), diameter);
  f->addRow(new QLabel(tr("Left-drag in a slice view; the stroke is applied on release."), stack));
  page(&f);
  QStringList presets{tr("Custom")};
  for (const auto& p : editor::boneThresholdPresets()) presets << QString::fromStdString(p.label);
  auto* preset = combo(stack, "preset", presets);
  auto* low = spin(stack, "low", -32768, 65535, 226, 1, tr(" HU"));
  auto* high = spin(stack, "high", -32768, 65535, 3071, 1, tr(" HU"));
  connect(preset, &QComboBox::currentIndexChanged, this, [low, high](int i) {
    if (i <= 0) return;
    const auto& p = editor::boneThresholdPresets()[std::size_t(i - 1)];
    low->setValue(p.low);
    high->setValue(p.high);
  });
  preset->setCurrentIndex(1);
  f->addRow(tr("Preset"), preset);
  f->addRow(tr("From"), low);
  f->addRow(tr("To"), high);
  page(&f);
  f->addRow(tr("Islands"), combo(stack, "islands", {tr("Keep the largest"), tr("Remove smaller than"), tr("Split into segments")}));
  f->addRow(tr("Minimum size"), spin(stack, "min-mm3", 0, 1e7, 10, 1, tr(" mm³")));
  page(&f);
  f->addRow(tr("Margin"), spin(stack, "margin", -50, 50, 1.0, 0.25, tr(" mm")));
  f->addRow(new QLabel(tr("Positive grows, negative shrinks."), stack));
  page(&f);
  f->addRow(tr("Method"), combo(stack, "smoothing", {tr("Median"), tr("Opening (removes extrusions)"), tr("Closing (fills holes)")}));
  f->addRow(tr("Kernel"), spin(stack, "kernel", 0.1, 50, 3.0, 0.5, tr(" mm")));
  page(&f);
  f->addRow(tr("Operation"), combo(stack, "logical", {tr("Copy"), tr("Add"), tr("Subtract"), tr("Intersect")}));
  f->addRow(tr("Other segment"), combo(stack, "other", {}));
  page(&f);
  f->addRow(new QLabel(tr("Fills the slices between the ones drawn, along the axis the drawn slices are on."), stack));
  return stack;
}

QDoubleSpinBox* SegmentEditorPanel::number(const QString& name) const { return findChild<QDoubleSpinBox*>(name); }
QComboBox* SegmentEditorPanel::choice(const QString& name) const { return findChild<QComboBox*>(name); }

bool SegmentEditorPanel::brushActive() const {
  return model_->ready() && (effect_->currentIndex() == Paint || effect_->currentIndex() == Erase);
}

QString SegmentEditorPanel::effectSpec() const {
  switch (effect_->currentIndex()) {
    case Threshold: return QString("threshold:%1:%2").arg(number("low")->value()).arg(number("high")->value());
    case Margin: return QString("margin:%1").arg(number("margin")->value());
    case FillBetween: return "fill-between-slices";
    default: return {};
  }
}

void SegmentEditorPanel::onEffectChanged() {
  const int e = effect_->currentIndex();
  parameters_->setCurrentIndex(e <= Paint ? e : e - 1);  // Paint and Erase share a page
  model_->setErasing(e == Erase);
  refresh();
  emit brushChanged(brushActive(), model_->brushDiameterMm());
}

void SegmentEditorPanel::refresh() {
  refreshing_ = true;
  const bool ready = model_->ready();
  target_->setText(ready ? tr("Editing the segmentation of the shown data set.") : model_->notReadyReason());
  create_->setVisible(!ready && model_->document() && !model_->notReadyReason().startsWith(tr("Open")));
  segments_->clear();
  QComboBox* other = choice("other");
  const QString otherText = other->currentText();
  other->clear();
  for (int i = 0; i < model_->segmentCount(); ++i) {
    auto* item = new QListWidgetItem(model_->segmentName(i), segments_);
    QPixmap swatch(14, 14);
    swatch.fill(qcolor(model_->segmentColor(i)));
    item->setIcon(QIcon(swatch));
    item->setFlags(item->flags() | Qt::ItemIsEditable);
    if (i != model_->selected()) other->addItem(model_->segmentName(i));
  }
  if (const int i = other->findText(otherText); i >= 0) other->setCurrentIndex(i);
  segments_->setCurrentRow(model_->selected());
  const bool running = model_->running();
  const bool noApply = effect_->currentIndex() <= Erase;  // none, or the brush (applied on release)
  apply_->setVisible(!noApply);
  apply_->setEnabled(ready && !running && model_->selected() >= 0 &&
                     (effect_->currentIndex() != Threshold || model_->hasIntensity()));
  if (effect_->currentIndex() == Threshold && ready && !model_->hasIntensity())
    status_->setText(tr("Threshold needs an image: this data set's image is its label map."));
  cancel_->setEnabled(running);
  undo_->setEnabled(model_->canUndo());
  redo_->setEnabled(model_->canRedo());
  undo_->setToolTip(model_->canUndo() ? tr("Undo %1").arg(model_->undoLabel()) : QString());
  redo_->setToolTip(model_->canRedo() ? tr("Redo %1").arg(model_->redoLabel()) : QString());
  segments_->setEnabled(ready && !running);
  refreshing_ = false;
  emit brushChanged(brushActive(), model_->brushDiameterMm());
}

}  // namespace fivrs
