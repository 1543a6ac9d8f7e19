#pragma once
// The Segments panel's table as a Qt item model over the Document: one row per segment of the
// active data set. Edits go through the Document, so every view hears about them at once.
#include <QAbstractTableModel>
#include <QStringList>

namespace fivrs {

class Document;

class SegmentTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Color, Name, Label, Layer, Voxels, Visible2D, Visible3D, Opacity, Critical, Material, ColumnCount };
  // Material column: DisplayRole is what a user reads ("Otic capsule"), EditRole and setData take
  // the file word ("otic_capsule", core/Segment.h). Setting it sets hardness and critical too.
  // The words in menu order, for an editor's choices:
  static QStringList materialKeys();

  explicit SegmentTableModel(Document* document, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;

 private:
  Document* document_;
};

}  // namespace fivrs
