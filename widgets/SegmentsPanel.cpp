#include "SegmentsPanel.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QStyledItemDelegate>
#include <QTableView>
#include <QVBoxLayout>

#include "Bind.h"
#include "model/Document.h"
#include "model/SegmentTableModel.h"

namespace fivrs {

namespace {
// Opacity is edited as 0.00..1.00 in steps of 0.05.
class OpacityDelegate : public QStyledItemDelegate {
 public:
  using QStyledItemDelegate::QStyledItemDelegate;
  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex&) const override {
    auto* spin = new QDoubleSpinBox(parent);
    spin->setRange(0.0, 1.0);
    spin->setSingleStep(0.05);
    spin->setDecimals(2);
    return spin;
  }
};

// The material is picked from the six tissues; the model takes the file word (EditRole).
class MaterialDelegate : public QStyledItemDelegate {
 public:
  using QStyledItemDelegate::QStyledItemDelegate;
  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex&) const override {
    auto* combo = new QComboBox(parent);
    combo->setObjectName("material-editor");
    for (const QString& key : SegmentTableModel::materialKeys()) combo->addItem(labelOf(key), key);
    return combo;
  }
  void setEditorData(QWidget* editor, const QModelIndex& index) const override {
    auto* combo = static_cast<QComboBox*>(editor);
    combo->setCurrentIndex(combo->findData(index.data(Qt::EditRole).toString()));
  }
  void setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const override {
    model->setData(index, static_cast<QComboBox*>(editor)->currentData().toString(), Qt::EditRole);
  }

 private:
  // What the model shows for that word (its DisplayRole text), so list and cell read the same.
  static QString labelOf(const QString& key) {
    const auto m = tissueMaterialFromKey(key.toStdString());
    return m ? QCoreApplication::translate("fivrs::SegmentTableModel", tissueMaterialLabel(*m)) : key;
  }
};
}  // namespace

SegmentsPanel::SegmentsPanel(Document* document, QWidget* parent)
    : QWidget(parent), document_(document), model_(new SegmentTableModel(document, this)) {
  setObjectName("segments-panel");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);

  table_ = new QTableView(this);
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(22);
  // Every column fits its contents except the name, which gets a fixed share, so the
  // visibility and critical check boxes stay in view in a narrow dock.
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(SegmentTableModel::Name, QHeaderView::Interactive);
  table_->horizontalHeader()->resizeSection(SegmentTableModel::Name, table_->fontMetrics().horizontalAdvance("Semicircular_Ca"));
  table_->setItemDelegateForColumn(SegmentTableModel::Opacity, new OpacityDelegate(table_));
  table_->setItemDelegateForColumn(SegmentTableModel::Material, new MaterialDelegate(table_));
  connect(table_, &QTableView::doubleClicked, this, [this](const QModelIndex& index) {
    if (index.column() == SegmentTableModel::Color) editColor(index.row());
  });
  layout->addWidget(table_, 1);

  auto* buttons = new QHBoxLayout;
  auto* showAll = new QPushButton(tr("Show all"), this);
  auto* hideAll = new QPushButton(tr("Hide all"), this);
  connect(showAll, &QPushButton::clicked, this, [this] { setAllVisible(true); });
  connect(hideAll, &QPushButton::clicked, this, [this] { setAllVisible(false); });
  buttons->addWidget(showAll);
  buttons->addWidget(hideAll);
  buttons->addStretch(1);
  layout->addLayout(buttons);

  // Slice overlay: how labels are drawn over the intensities in the slice views.
  auto* overlay = new QHBoxLayout;
  auto* fill = new QCheckBox(tr("Fill"), this);
  auto* outline = new QCheckBox(tr("Outline"), this);
  auto* opacity = new QSlider(Qt::Horizontal, this);
  opacity->setObjectName("overlay-opacity");
  opacity->setRange(0, 100);
  opacity->setToolTip(tr("Opacity of the label fill in the slice views"));
  bind(fill, document_->sliceDisplay.overlayFill);
  bind(outline, document_->sliceDisplay.overlayOutline);
  bind(opacity, document_->sliceDisplay.overlayOpacity, 100.0);
  overlay->addWidget(new QLabel(tr("Slice overlay:"), this));
  overlay->addWidget(fill);
  overlay->addWidget(outline);
  overlay->addWidget(new QLabel(tr("opacity"), this));
  overlay->addWidget(opacity, 1);
  layout->addLayout(overlay);
}

void SegmentsPanel::editColor(int row) {
  const Segment* s = document_->segment(row);
  if (!s) return;
  const QColor initial = QColor::fromRgbF(float(s->color.r), float(s->color.g), float(s->color.b));
  const QColor c = QColorDialog::getColor(initial, this, tr("Colour of %1").arg(QString::fromStdString(s->name)));
  if (c.isValid()) document_->setSegmentColor(row, {c.redF(), c.greenF(), c.blueF()});
}

void SegmentsPanel::setAllVisible(bool visible) {
  for (int s = 0; s < document_->segmentCount(); ++s) {
    document_->setSegmentVisible2D(s, visible);
    document_->setSegmentVisible3D(s, visible);
  }
}

}  // namespace fivrs
