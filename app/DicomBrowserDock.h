#pragma once
// The DICOM browser dock: scan a folder (headers only, on a worker thread, with progress and
// Cancel), list Patient > Study > Series with the geometry warnings, preview the selected series
// (its middle slice, decoded on a worker thread) and load it into the document.
#include <QWidget>
#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "io/DataSource.h"
#include "io/dicom/DicomReader.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QStandardItemModel;
class QTreeView;

namespace fivrs {

class Document;

class DicomBrowserDock : public QWidget {
  Q_OBJECT
 public:
  explicit DicomBrowserDock(Document* document, QWidget* parent = nullptr);
  ~DicomBrowserDock() override;

  // Scans PATH in the background; listingReady() fires when the tree is filled.
  void scan(const QString& path);
  bool busy() const { return busy_; }
  // The folder or file scanned last.
  const QString& scannedPath() const { return path_; }
  const std::vector<DicomSeriesInfo>& series() const { return series_; }
  QTreeView* tree() const { return tree_; }
  // Loads the selected series (or the series with this UID) into the document, in the background.
  void loadSeries(const QString& seriesUid);

 signals:
  void listingReady();
  void seriesLoaded(const QString& seriesUid, bool ok, const QString& message);

 private:
  void fillTree();
  void onSelectionChanged();
  void preview(const QString& seriesUid);
  // Decodes one series on a worker thread, keeps it as the preview, then calls done.
  void readSeries(const QString& seriesUid, std::function<void(std::shared_ptr<const LoadResult>)> done);
  void setBusy(bool busy, const QString& what);

  Document* document_;
  QString path_;
  std::vector<DicomSeriesInfo> series_;
  QStandardItemModel* model_;
  QTreeView* tree_;
  QLabel* thumbnail_;
  QLabel* status_;
  QProgressBar* progress_;
  QPushButton* cancel_;
  QPushButton* load_;
  std::shared_ptr<std::atomic<bool>> cancelFlag_;
  bool busy_ = false;
  // The last series decoded for a preview, reused when the user then loads it.
  QString previewUid_;
  std::shared_ptr<const LoadResult> previewResult_;
};

}  // namespace fivrs
