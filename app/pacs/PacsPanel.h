#pragma once
// The PACS dock: a thin view over PacsModel. Top: the server in use and "Servers...". Query:
// patient name, ID, birth date, study dates (from, to), modality, accession, description;
// Search lists the matching studies, expanding one asks for its series. Retrieve (C-GET or
// C-MOVE) brings the selected study or series into the local store with progress and Cancel.
// Bottom: the local store (study > series, file count, complete or not, where), Open and Delete.
#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace fivrs {

class PacsModel;

class PacsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PacsPanel(PacsModel* model, QWidget* parent = nullptr);

  PacsModel* model() const { return model_; }
  // The query fields, by what they filter (tests fill them as a user would).
  QLineEdit* field(const QString& name) const;
  QPushButton* searchButton() const { return search_; }
  QPushButton* retrieveButton() const { return retrieve_; }
  QPushButton* cancelButton() const { return cancel_; }
  QComboBox* methodCombo() const { return method_; }
  QTreeWidget* results() const { return results_; }
  QTreeWidget* stored() const { return stored_; }
  QPushButton* openButton() const { return open_; }
  QPushButton* deleteButton() const { return delete_; }
  QLabel* statusLabel() const { return status_; }

  void search();
  void retrieveSelected();
  void refreshStore();

 signals:
  // The user asked to open a stored series (a folder) or study (its folder: the DICOM browser
  // lists its series).
  void openSeriesRequested(const QString& folder);
  void openStudyRequested(const QString& folder);

 private:
  void refreshServers();
  void showStudies(const QString& error);
  void showSeries(const QString& studyUid, const QString& error);
  void onExpanded(QTreeWidgetItem* item);
  void openSelected();
  void deleteSelected();
  void setStatus(const QString& text);
  void updateButtons();

  PacsModel* model_;
  QComboBox* server_;
  QList<QLineEdit*> fields_;
  QPushButton* search_;
  QTreeWidget* results_;
  QComboBox* method_;
  QPushButton* retrieve_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QTreeWidget* stored_;
  QPushButton* open_;
  QPushButton* delete_;
  QLabel* status_;
};

}  // namespace fivrs
