#pragma once
// The Segments dock: the segment table (colour, name, label, layer, voxels, 2D/3D visibility,
// opacity, critical, material picked from a list) and the slice-overlay settings. A thin view:
// everything lives in the Document and its SegmentTableModel.
#include <QWidget>

class QTableView;

namespace fivrs {

class Document;
class SegmentTableModel;

class SegmentsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SegmentsPanel(Document* document, QWidget* parent = nullptr);
  QTableView* table() const { return table_; }
  SegmentTableModel* model() const { return model_; }

 private:
  void editColor(int row);
  void setAllVisible(bool visible);

  Document* document_;
  SegmentTableModel* model_;
  QTableView* table_;
};

}  // namespace fivrs
