#pragma once
// The Data panel's table: one row per loaded data set (name, dims, spacing, type, segments).
#include <QAbstractTableModel>

namespace fivrs {

class Document;

class DatasetTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Name, Dims, Spacing, Type, Segments, Format, ColumnCount };

  explicit DatasetTableModel(Document* document, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 private:
  Document* document_;
};

}  // namespace fivrs
