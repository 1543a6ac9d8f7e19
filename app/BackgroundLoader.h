#pragma once
// Loads a data source on a worker thread with a progress dialog and a Cancel button, so a big
// DICOM folder never freezes the workstation. The result arrives on the GUI thread.
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>

#include "io/DataSource.h"

class QProgressDialog;
class QWidget;

namespace fivrs {

class BackgroundLoader : public QObject {
  Q_OBJECT
 public:
  explicit BackgroundLoader(QWidget* dialogParent);
  ~BackgroundLoader() override;

  bool busy() const { return busy_; }
  // Starts loading; false when a load is already running.
  bool start(const QString& path);

 signals:
  // Exactly one per start(): the result (ok() or with its error; "cancelled" when the user
  // cancelled).
  void finished(const QString& path, std::shared_ptr<const LoadResult> result);

 private:
  QWidget* dialogParent_;
  QProgressDialog* dialog_ = nullptr;
  std::shared_ptr<std::atomic<bool>> cancel_;
  bool busy_ = false;
};

}  // namespace fivrs
