#include "SegmentTableModel.h"

#include <QColor>

#include "Document.h"

namespace fivrs {

namespace {
bool isCheckColumn(int c) {
  return c == SegmentTableModel::Visible2D || c == SegmentTableModel::Visible3D ||
         c == SegmentTableModel::Critical;
}
QColor toQColor(const Color& c) { return QColor::fromRgbF(float(c.r), float(c.g), float(c.b)); }
}  // namespace

SegmentTableModel::SegmentTableModel(Document* document, QObject* parent)
    : QAbstractTableModel(parent), document_(document) {
  auto resetAll = [this] { beginResetModel(); endResetModel(); };
  connect(document_, &Document::activeDatasetChanged, this, resetAll);
  connect(document_, &Document::datasetsChanged, this, resetAll);
  connect(document_, &Document::segmentationReplaced, this, resetAll);
  connect(document_, &Document::segmentChanged, this, [this](int row) {
    emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
  });
}

int SegmentTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : document_->segmentCount();
}

int SegmentTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant SegmentTableModel::data(const QModelIndex& index, int role) const {
  const Segment* s = document_->segment(index.row());
  if (!s) return {};
  const int c = index.column();
  if (role == Qt::CheckStateRole && isCheckColumn(c)) {
    const bool on = c == Visible2D ? s->visible2D : c == Visible3D ? s->visible3D : s->critical;
    return on ? Qt::Checked : Qt::Unchecked;
  }
  if (role == Qt::DecorationRole && c == Color) return toQColor(s->color);
  if (role == Qt::EditRole && c == Color) return toQColor(s->color);
  if (role == Qt::ToolTipRole) {
    if (c == Critical) return tr("Warn when the burr comes near this structure");
    if (c == Material)
      return tr("What the drill meets: hardness %1 (cortical bone = 1). Double-click to change; the hardness and "
                "critical flag follow the material")
          .arg(s->hardness, 0, 'g', 3);
    if (c == Color) return tr("Double-click to change the colour");
  }
  if (role == Qt::TextAlignmentRole && (c == Label || c == Layer || c == Voxels || c == Opacity))
    return int(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole && role != Qt::EditRole) return {};
  switch (c) {
    case Name: return QString::fromStdString(s->name);
    case Label: return s->labelValue;
    case Layer: return s->layer;
    case Voxels: {
      const auto& counts = document_->segmentVoxelCounts(document_->activeIndex());
      const auto row = static_cast<std::size_t>(index.row());
      return row < counts.size() ? QVariant(qulonglong(counts[row])) : QVariant();
    }
    case Opacity: return role == Qt::EditRole ? QVariant(s->opacity) : QVariant(QString::number(s->opacity, 'f', 2));
    case Material:
      return role == Qt::EditRole ? QString::fromLatin1(tissueMaterialKey(s->material))
                                  : tr(tissueMaterialLabel(s->material));
    default: return {};
  }
}

bool SegmentTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  const int row = index.row();
  if (!document_->segment(row)) return false;
  const int c = index.column();
  if (role == Qt::CheckStateRole && isCheckColumn(c)) {
    const bool on = value.toInt() == Qt::Checked;
    if (c == Visible2D) document_->setSegmentVisible2D(row, on);
    else if (c == Visible3D) document_->setSegmentVisible3D(row, on);
    else document_->setSegmentCritical(row, on);
    return true;
  }
  if (role != Qt::EditRole) return false;
  if (c == Name) {
    const QString name = value.toString().trimmed();
    if (name.isEmpty()) return false;
    document_->setSegmentName(row, name.toStdString());
    return true;
  }
  if (c == Opacity) {
    bool ok = false;
    const double o = value.toDouble(&ok);
    if (!ok) return false;
    document_->setSegmentOpacity(row, o);
    return true;
  }
  if (c == Material) {
    const auto material = tissueMaterialFromKey(value.toString().toStdString());
    if (!material) return false;
    document_->setSegmentMaterial(row, *material);
    return true;
  }
  if (c == Color) {
    const QColor q = value.value<QColor>();
    if (!q.isValid()) return false;
    document_->setSegmentColor(row, {q.redF(), q.greenF(), q.blueF()});
    return true;
  }
  return false;
}

QStringList SegmentTableModel::materialKeys() {
  QStringList keys;
  for (TissueMaterial m : kAllTissueMaterials) keys << QString::fromLatin1(tissueMaterialKey(m));
  return keys;
}

QVariant SegmentTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  static const char* kTitles[ColumnCount] = {"", "Name", "Label", "Layer", "Voxels",
                                             "2D", "3D", "Opacity", "Critical", "Material"};
  return section >= 0 && section < ColumnCount ? tr(kTitles[section]) : QVariant();
}

Qt::ItemFlags SegmentTableModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (!index.isValid()) return f;
  if (isCheckColumn(index.column())) f |= Qt::ItemIsUserCheckable;
  if (index.column() == Name || index.column() == Opacity || index.column() == Color || index.column() == Material)
    f |= Qt::ItemIsEditable;
  return f;
}

}  // namespace fivrs
