#pragma once
// The Data dock: loaded data sets (name, dims, spacing, type); select to show, close.
#include <QWidget>

class QTableView;

namespace fivrs {

class Document;
class DatasetTableModel;

class DataPanel : public QWidget {
  Q_OBJECT
 public:
  explicit DataPanel(Document* document, QWidget* parent = nullptr);
  QTableView* table() const { return table_; }

 signals:
  void openRequested();

 private:
  Document* document_;
  DatasetTableModel* model_;
  QTableView* table_;
};

}  // namespace fivrs
