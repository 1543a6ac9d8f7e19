#pragma once
// The PACS panel's logic, without widgets (tests drive it headless against a real Orthanc): the
// settings, the query results (studies, and each study's series once asked for), one retrieval
// at a time into the local store with progress and cancel, pushes received while the workstation
// runs, and the store's list. Network calls run on worker threads; every signal arrives on the
// thread that owns the model (the GUI thread).
#include <QObject>
#include <QString>
#include <QThread>
#include <atomic>
#include <map>
#include <memory>
#include <vector>

#include "PacsSettings.h"
#include "io/pacs/PacsTypes.h"
#include "io/store/LocalDicomStore.h"

namespace fivrs {
namespace pacs {
class IncomingFolder;
class StorageScp;
}  // namespace pacs

class PacsModel : public QObject {
  Q_OBJECT
 public:
  explicit PacsModel(PacsSettings settings, QObject* parent = nullptr);
  ~PacsModel() override;  // cancels and waits for the workers

  const PacsSettings& settings() const { return settings_; }
  // Takes new settings (the servers dialog): reopens the store if its folder changed and
  // restarts the push receiver as configured. The caller persists them (PacsSettings::save).
  void setSettings(const PacsSettings& settings);

  // The local store; null when it cannot be opened (storeError() says why).
  store::LocalDicomStore* store() const { return store_.get(); }
  QString storeError() const { return storeError_; }
  std::vector<store::StoredSeries> storedSeries() const;
  bool removeStudy(const QString& studyUid, QString* error);
  // Lists the DICOM series of a folder opened from files (the DICOM browser) in the store, where
  // they are (headers read on a worker; storeChanged when listed). Folders inside the store are
  // its own and left alone.
  void recordImport(const QString& folder);

  bool busy() const { return running_ > 0; }
  // C-ECHO of the server at `index` -> echoFinished.
  void echo(int index);
  void echo(const pacs::PacsServer& server);
  // C-FIND of studies on the current server -> studiesFound; the previous results are dropped.
  void findStudies(pacs::PacsQuery filters);
  const std::vector<pacs::PacsRecord>& studies() const { return studies_; }
  // C-FIND of a study's series -> seriesFound; then seriesOf() has them.
  void findSeries(const QString& studyUid);
  const std::vector<pacs::PacsRecord>* seriesOf(const QString& studyUid) const;

  // Retrieves a study (seriesUid empty) or one series into the store, by C-GET or C-MOVE ->
  // retrieveProgress..., retrieveFinished; the store lists each series, complete or not.
  // False when a retrieval already runs or no server is configured.
  bool retrieve(const QString& studyUid, const QString& seriesUid, bool move);
  bool retrieving() const { return retrieving_; }
  void cancelRetrieve();

  // Our storage SCP for pushes (settings().receivePushes); false with *error (port in use).
  bool startReceiving(QString* error);
  void stopReceiving();
  bool receiving() const { return receiver_ != nullptr; }

 signals:
  void echoFinished(bool ok, const QString& message);
  void studiesFound(const QString& error);  // "" on success
  void seriesFound(const QString& studyUid, const QString& error);
  void retrieveProgress(int received, int expected);
  void retrieveFinished(bool ok, const QString& message);
  void storeChanged();
  void receivingChanged(bool receiving);
  void pushReceived(const QString& message);

 private:
  // Runs `work` on a worker thread and `done` here afterwards (never after the model is gone).
  void run(std::function<void()> work, std::function<void()> done);
  void openStore();
  void addToStore(const std::vector<pacs::RetrievedSeries>& series, const QString& source);

  PacsSettings settings_;
  std::unique_ptr<store::LocalDicomStore> store_;
  QString storeError_;
  std::vector<pacs::PacsRecord> studies_;
  std::map<QString, std::vector<pacs::PacsRecord>> series_;
  int findGeneration_ = 0;  // answers of an older search are dropped
  std::vector<QThread*> workers_;
  int running_ = 0;
  bool retrieving_ = false;
  std::shared_ptr<std::atomic<bool>> cancel_;
  std::unique_ptr<pacs::IncomingFolder> pushFolder_;
  std::unique_ptr<pacs::StorageScp> receiver_;
};

}  // namespace fivrs
