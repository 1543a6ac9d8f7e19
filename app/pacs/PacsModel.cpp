#include "PacsModel.h"

#include <QDir>
#include <QPointer>

#include <algorithm>

#include "io/pacs/IncomingFolder.h"
#include "io/pacs/PacsClient.h"
#include "io/pacs/StorageScp.h"

namespace fivrs {

namespace {
QString qs(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

PacsModel::PacsModel(PacsSettings settings, QObject* parent) : QObject(parent), settings_(std::move(settings)) {
  openStore();
  if (settings_.receivePushes) {
    QString error;
    startReceiving(&error);  // a port in use is shown by the panel (receiving() stays false)
  }
}

PacsModel::~PacsModel() {
  if (cancel_) *cancel_ = true;
  for (QThread* w : workers_) {
    w->wait();
    delete w;
  }
  stopReceiving();
}

void PacsModel::openStore() {
  std::string error, warning;
  store_ = store::LocalDicomStore::open(settings_.effectiveStoreFolder().toStdString(), &error, &warning);
  storeError_ = store_ ? qs(warning) : qs(error);
}

void PacsModel::setSettings(const PacsSettings& settings) {
  const bool storeMoved = settings.effectiveStoreFolder() != settings_.effectiveStoreFolder();
  const bool receiverChanged = settings.receivePushes != settings_.receivePushes ||
                               settings.storagePort != settings_.storagePort || settings.aeTitle != settings_.aeTitle;
  settings_ = settings;
  if (storeMoved || receiverChanged) stopReceiving();
  if (storeMoved) {
    openStore();
    emit storeChanged();
  }
  if (settings_.receivePushes && !receiving()) {
    QString error;
    if (!startReceiving(&error)) emit pushReceived(error);
  }
}

std::vector<store::StoredSeries> PacsModel::storedSeries() const {
  return store_ ? store_->series() : std::vector<store::StoredSeries>{};
}

bool PacsModel::removeStudy(const QString& studyUid, QString* error) {
  std::string why;
  if (!store_ || !store_->removeStudy(studyUid.toStdString(), &why)) {
    *error = store_ ? qs(why) : storeError_;
    return false;
  }
  emit storeChanged();
  return true;
}

void PacsModel::recordImport(const QString& folder) {
  if (!store_ || store_->contains(folder.toStdString())) return;  // the store's own series are listed already
  auto found = std::make_shared<std::vector<store::StoredSeries>>();
  auto error = std::make_shared<std::string>();
  // Header reading on a worker (a CT is thousands of files); the index is written here.
  run([folder, found, error] { *found = store::LocalDicomStore::scanFolder(folder.toStdString(), "import", error.get()); },
      [this, found, error] {
        if (!store_ || found->empty()) return;  // nothing to list
        std::string why;
        if (store_->add(*found, &why)) emit storeChanged();
      });
}

void PacsModel::run(std::function<void()> work, std::function<void()> done) {
  QThread* worker = QThread::create(std::move(work));
  workers_.push_back(worker);
  ++running_;
  connect(worker, &QThread::finished, this, [this, worker, done = std::move(done)] {
    workers_.erase(std::remove(workers_.begin(), workers_.end(), worker), workers_.end());
    worker->deleteLater();
    --running_;
    done();
  });
  worker->start();
}

void PacsModel::echo(int index) {
  if (index < 0 || index >= static_cast<int>(settings_.servers.size())) {
    emit echoFinished(false, tr("No server selected"));
    return;
  }
  echo(settings_.servers[index].server);
}

void PacsModel::echo(const pacs::PacsServer& server) {
  auto error = std::make_shared<std::string>();
  auto ok = std::make_shared<bool>(false);
  const pacs::LocalAe local = settings_.local();
  run([server, local, error, ok] { *ok = pacs::PacsClient(server, local).echo(error.get()); },
      [this, server, error, ok] {
        emit echoFinished(*ok, *ok ? tr("%1 answers (C-ECHO)").arg(qs(server.text())) : qs(*error));
      });
}

void PacsModel::findStudies(pacs::PacsQuery filters) {
  const PacsServerEntry* entry = settings_.currentServer();
  if (!entry) {
    emit studiesFound(tr("Add a PACS server first (Servers...)"));
    return;
  }
  filters.level = pacs::QueryLevel::Study;
  const int generation = ++findGeneration_;
  studies_.clear();
  series_.clear();
  auto found = std::make_shared<std::vector<pacs::PacsRecord>>();
  auto error = std::make_shared<std::string>();
  const pacs::PacsServer server = entry->server;
  const pacs::LocalAe local = settings_.local();
  run([server, local, filters, found, error] { pacs::PacsClient(server, local).find(filters, found.get(), error.get()); },
      [this, generation, found, error] {
        if (generation != findGeneration_) return;
        studies_ = *found;
        emit studiesFound(qs(*error));
      });
}

void PacsModel::findSeries(const QString& studyUid) {
  const PacsServerEntry* entry = settings_.currentServer();
  if (!entry) return;
  const int generation = findGeneration_;
  pacs::PacsQuery q;
  q.level = pacs::QueryLevel::Series;
  q.studyUid = studyUid.toStdString();
  auto found = std::make_shared<std::vector<pacs::PacsRecord>>();
  auto error = std::make_shared<std::string>();
  const pacs::PacsServer server = entry->server;
  const pacs::LocalAe local = settings_.local();
  run([server, local, q, found, error] { pacs::PacsClient(server, local).find(q, found.get(), error.get()); },
      [this, generation, studyUid, found, error] {
        if (generation != findGeneration_) return;
        if (error->empty()) series_[studyUid] = *found;
        emit seriesFound(studyUid, qs(*error));
      });
}

const std::vector<pacs::PacsRecord>* PacsModel::seriesOf(const QString& studyUid) const {
  const auto it = series_.find(studyUid);
  return it == series_.end() ? nullptr : &it->second;
}

bool PacsModel::retrieve(const QString& studyUid, const QString& seriesUid, bool move) {
  const PacsServerEntry* entry = settings_.currentServer();
  if (retrieving_ || !entry || !store_) return false;
  retrieving_ = true;
  // C-MOVE arrives on our storage port: the push receiver, if on, gives it up meanwhile.
  const bool resumePushes = move && receiving();
  if (resumePushes) stopReceiving();
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  pacs::RetrieveRequest request;
  request.studyUid = studyUid.toStdString();
  request.seriesUid = seriesUid.toStdString();
  request.move = move;
  request.outFolder = store_->root();
  request.cancel = cancel_.get();
  QPointer<PacsModel> self(this);
  request.progress = [self](int received, int expected) {
    // From the retrieving (or SCP) thread: queued to the model's.
    // (The model waits for this thread before it is destroyed.)
    if (self)
      QMetaObject::invokeMethod(
          self.data(), [self, received, expected] { if (self) emit self->retrieveProgress(received, expected); },
          Qt::QueuedConnection);
  };
  auto result = std::make_shared<pacs::RetrieveResult>();
  const pacs::PacsServer server = entry->server;
  const pacs::LocalAe local = settings_.local();
  auto cancel = cancel_;  // alive while the worker runs
  run([server, local, request, result, cancel] { *result = pacs::PacsClient(server, local).retrieve(request); },
      [this, server, result, resumePushes] {
        retrieving_ = false;
        addToStore(result->series, "pacs " + qs(server.text()));
        if (resumePushes) {
          QString error;
          startReceiving(&error);
        }
        QString message;
        if (result->ok) message = tr("Retrieved %1 file(s) in %2 series").arg(result->files).arg(result->series.size());
        else if (result->cancelled) message = tr("Retrieval cancelled; what arrived is kept as incomplete");
        else message = qs(result->error);
        emit retrieveFinished(result->ok, message);
      });
  return true;
}

void PacsModel::cancelRetrieve() {
  if (cancel_) *cancel_ = true;
}

void PacsModel::addToStore(const std::vector<pacs::RetrievedSeries>& series, const QString& source) {
  if (!store_) return;
  std::string ignored;  // a series with no file has no folder to list
  for (const pacs::RetrievedSeries& s : series)
    if (s.files > 0) store_->addSeries(s.folder, s.complete, source.toStdString(), &ignored);
  emit storeChanged();
}

bool PacsModel::startReceiving(QString* error) {
  if (receiving()) return true;
  if (!store_) {
    *error = storeError_;
    return false;
  }
  pushFolder_ = std::make_unique<pacs::IncomingFolder>(store_->root());
  auto scp = std::make_unique<pacs::StorageScp>(settings_.local(), *pushFolder_);
  QPointer<PacsModel> self(this);
  scp->setFinishEachAssociation([self](const std::vector<pacs::RetrievedSeries>& series) {
    if (!self) return;
    QMetaObject::invokeMethod(
        self.data(),
        [self, series] {
          if (!self) return;
          self->addToStore(series, "push");
          int files = 0;
          for (const auto& s : series) files += s.files;
          emit self->pushReceived(tr("Received %1 file(s) in %2 series").arg(files).arg(series.size()));
        },
        Qt::QueuedConnection);
  });
  std::string why;
  if (!scp->start(&why)) {
    *error = qs(why);
    pushFolder_.reset();
    return false;
  }
  receiver_ = std::move(scp);
  emit receivingChanged(true);
  return true;
}

void PacsModel::stopReceiving() {
  if (!receiver_) return;
  receiver_->stop();
  receiver_.reset();
  pushFolder_.reset();
  emit receivingChanged(false);
}

}  // namespace fivrs
