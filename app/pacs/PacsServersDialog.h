#pragma once
// The PACS servers dialog, as in 3D Slicer's DICOM settings: a table of servers (name, AE title,
// host, port) with Add, Remove and Test (C-ECHO, answered below the table), our AE title, our
// storage port and whether the workstation accepts pushes, the local store's folder. OK keeps
// the settings only when every row is usable (the problem is shown otherwise).
#include <QDialog>

#include "PacsSettings.h"

class QCheckBox;
class QLabel;
class QLineEdit;
class QSpinBox;
class QTableWidget;

namespace fivrs {

class PacsModel;

class PacsServersDialog : public QDialog {
  Q_OBJECT
 public:
  PacsServersDialog(PacsModel* model, QWidget* parent = nullptr);

  // What the dialog shows now (OK applies it to the model).
  PacsSettings edited() const;
  QTableWidget* table() const { return table_; }
  QLabel* statusLabel() const { return status_; }
  void addRow(const PacsServerEntry& entry);
  void testSelected();

 private:
  void accept() override;

  PacsModel* model_;
  QTableWidget* table_;
  QLineEdit* aeTitle_;
  QSpinBox* port_;
  QSpinBox* timeout_;
  QCheckBox* pushes_;
  QLineEdit* storeFolder_;
  QLabel* status_;
};

}  // namespace fivrs
