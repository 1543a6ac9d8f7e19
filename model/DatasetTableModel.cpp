#include "DatasetTableModel.h"

#include <QFont>

#include "Document.h"

namespace fivrs {

DatasetTableModel::DatasetTableModel(Document* document, QObject* parent)
    : QAbstractTableModel(parent), document_(document) {
  auto resetAll = [this] { beginResetModel(); endResetModel(); };
  connect(document_, &Document::datasetsChanged, this, resetAll);
  connect(document_, &Document::activeDatasetChanged, this, resetAll);
  connect(document_, &Document::segmentationReplaced, this, resetAll);
}

int DatasetTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : document_->datasetCount();
}

int DatasetTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant DatasetTableModel::data(const QModelIndex& index, int role) const {
  auto d = document_->dataset(index.row());
  if (!d) return {};
  if (role == Qt::FontRole && index.row() == document_->activeIndex()) {
    QFont f;
    f.setBold(true);
    return f;
  }
  if (role == Qt::ToolTipRole) return QString::fromStdString(d->sourcePath);
  if (role != Qt::DisplayRole) return {};
  const ImageGeometry& g = d->geometry();
  switch (index.column()) {
    case Name: return QString::fromStdString(d->name);
    case Dims: return QString("%1 x %2 x %3").arg(g.dims[0]).arg(g.dims[1]).arg(g.dims[2]);
    case Spacing:
      return QString("%1 x %2 x %3 mm")
          .arg(g.spacing[0], 0, 'g', 4).arg(g.spacing[1], 0, 'g', 4).arg(g.spacing[2], 0, 'g', 4);
    case Type: return QString(scalarTypeName(d->image->scalarType()));
    case Segments: return d->segmentation ? int(d->segmentation->segments().size()) : 0;
    case Format: return QString::fromStdString(d->format);
    default: return {};
  }
}

QVariant DatasetTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  static const char* kTitles[ColumnCount] = {"Name", "Dims", "Spacing", "Type", "Segments", "Format"};
  return section >= 0 && section < ColumnCount ? tr(kTitles[section]) : QVariant();
}

}  // namespace fivrs
