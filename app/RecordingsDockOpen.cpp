// RecordingsDock: opening a session and finding the anatomy it was made on.
#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <optional>

#include "RecordingsDock.h"
#include "RunResponsively.h"
#include "ReplayModel.h"
#include "model/Document.h"
#include "io/replay/ReplayCarving.h"
#include "io/recording/SessionReader.h"

namespace fivrs {

namespace {

// The wait cursor while reading; taken down before any dialog.
struct WaitCursor {
  WaitCursor() { QGuiApplication::setOverrideCursor(Qt::WaitCursor); }
  ~WaitCursor() { QGuiApplication::restoreOverrideCursor(); }
  WaitCursor(const WaitCursor&) = delete;
  WaitCursor& operator=(const WaitCursor&) = delete;
};

}  // namespace

bool RecordingsDock::openRecording(const QString& path, const QString& sessionIdIn, const QString& anatomyPath) {
  fail(QString());
  if (!QFileInfo::exists(path)) {
    fail(tr("%1: no such file or folder").arg(path));
    return false;
  }
  std::optional<WaitCursor> wait;
  wait.emplace();
  recording::Recording rec;
  try {
    QString sessionId = sessionIdIn;
    if (QFileInfo(path).isDir() && sessionId.isEmpty()) {
      QStringList sessions;
      for (const std::string& s : recording::listSessions(path.toStdString())) sessions << QString::fromStdString(s);
      if (sessions.isEmpty()) {
        fail(tr("%1: no FIVRS recording (.h5 batch files) in this folder").arg(path));
        return false;
      }
      if (sessions.size() > 1) {
        wait.reset();
        sessionId = chooseSession_ ? chooseSession_(path, sessions) : QString();
        if (sessionId.isEmpty()) return false;  // cancelled
        wait.emplace();
      }
    }
    // Its messages name the file and what is wrong with it. A 20-minute session takes seconds.
    rec = runResponsively<recording::Recording>(this, tr("Reading %1...").arg(QDir::toNativeSeparators(path)), [&] {
      return recording::readRecording(path.toStdString(), sessionId.toStdString());
    });
  } catch (const std::exception& e) {
    fail(QString::fromStdString(e.what()));
    return false;
  }

  try {
    wait.reset();
    const std::shared_ptr<const Dataset> anatomy = findAnatomy(rec, anatomyPath);
    if (!anatomy) return false;  // cancelled
    wait.emplace();
    const std::shared_ptr<Dataset> previous = model_->dataset();
    model_->setRecording(std::move(rec), anatomy);  // throws before anything changes
    // One replay at a time: the previous one's data set goes (closing it must not end this one).
    attached_ = false;
    for (int i = 0; previous && i < document_->datasetCount(); ++i)
      if (document_->dataset(i) == previous) {
        document_->closeDataset(i);
        break;
      }
    sourcePath_ = path;
    onRecordingChanged();
    document_->addDataset(model_->dataset());
    // From now on the replay carves through the Document, which tells the views.
    model_->setOccupancyWriter([doc = document_, dataset = model_->dataset()](const auto& edit) {
      doc->editOccupancy(dataset, edit);
    });
    attached_ = true;
    updateDrill();
  } catch (const std::exception& e) {
    fail(tr("%1: %2").arg(QDir::toNativeSeparators(path), QString::fromStdString(e.what())));
    return false;
  }
  emit statusMessage(tr("Replaying %1").arg(QString::fromStdString(model_->dataset()->name)));
  return true;
}

std::shared_ptr<const Dataset> RecordingsDock::findAnatomy(const recording::Recording& rec, const QString& anatomyPath) {
  if (!anatomyPath.isEmpty()) {
    WaitCursor wait;
    return recording::loadRecordedAnatomy(rec, anatomyPath.toStdString());
  }
  // Open already (the trainee replays what was just drilled): no second copy of a big scan. Only
  // a data set on the same grid is hashed, and only a recorded hash can vouch for it.
  if (!rec.meta.anatomySha256.empty()) {
    WaitCursor wait;
    for (int i = 0; i < document_->datasetCount(); ++i) {
      const std::shared_ptr<Dataset> d = document_->dataset(i);
      if (d && d->image && d->geometry().dims == rec.meta.geometry.dims &&
          recording::anatomySha256(*d) == rec.meta.anatomySha256)
        return d;
    }
  }
  // The demo anatomy is built, not found: its name is the URI that builds it.
  const bool demo = rec.meta.anatomy.rfind("demo:", 0) == 0;
  const bool nextToIt = !recording::anatomyCandidates(rec).empty();
  QString detail;
  if (demo || nextToIt) {
    try {
      WaitCursor wait;
      return recording::loadRecordedAnatomy(rec, demo ? rec.meta.anatomy : std::string());
    } catch (const std::exception& e) {
      detail = QString::fromStdString(e.what());
    }
  }
  const QString name = QString::fromStdString(rec.meta.anatomy);
  QString folder;
  if (!rec.files.empty()) folder = QFileInfo(QString::fromStdString(rec.files.front())).absolutePath();
  QString why = tr("The anatomy '%1' this session was recorded on is not open and was not found next to the "
                   "recording (%2). Choose the file.").arg(name, QDir::toNativeSeparators(folder));
  if (!detail.isEmpty()) why += "\n\n" + detail;
  const QString chosen = chooseAnatomy_ ? chooseAnatomy_(name, why) : QString();
  if (chosen.isEmpty()) return nullptr;
  WaitCursor wait;
  return recording::loadRecordedAnatomy(rec, chosen.toStdString());
}

}  // namespace fivrs
