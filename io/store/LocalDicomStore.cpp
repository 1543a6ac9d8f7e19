#include "LocalDicomStore.h"

#include <QDateTime>
#include <QFile>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>

#include <atomic>
#include <filesystem>
#include <map>

#include "io/dicom/DicomScanner.h"

namespace fs = std::filesystem;

namespace fivrs::store {
namespace {

constexpr int kSchemaVersion = 1;

QString q(const std::string& s) { return QString::fromStdString(s); }
std::string s(const QVariant& v) { return v.toString().toStdString(); }

bool isHidden(const fs::path& p) {
  const std::string name = p.filename().string();
  return !name.empty() && name[0] == '.';
}

// FOLDER's own files (not its subfolders), sorted.
std::vector<std::string> filesIn(const fs::path& folder) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code fec;
    if (it->is_regular_file(fec) && !isHidden(it->path())) out.push_back(it->path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool inside(const fs::path& child, const fs::path& root) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(child, ec), r = fs::weakly_canonical(root, ec);
  const auto [rootEnd, childIt] = std::mismatch(r.begin(), r.end(), c.begin(), c.end());
  return rootEnd == r.end() && c != r;
}

StoredSeries fromHeader(const dicom::DicomFile& f) {
  StoredSeries st;
  st.studyUid = f.studyUid;
  st.seriesUid = f.seriesUid;
  st.patientName = f.patientName;
  st.patientId = f.patientId;
  st.studyDate = f.studyDate;
  st.studyDescription = f.studyDescription;
  st.modality = f.modality;
  st.seriesDescription = f.seriesDescription;
  return st;
}

std::string sqlError(const QSqlQuery& query) { return query.lastError().text().toStdString(); }

}  // namespace

LocalDicomStore::LocalDicomStore(std::string root) : root_(std::move(root)) {
  static std::atomic<int> serial{0};
  connection_ = "fivrs-store-" + std::to_string(++serial);
}

LocalDicomStore::~LocalDicomStore() {
  {
    QSqlDatabase db = QSqlDatabase::database(q(connection_), false);
    if (db.isOpen()) db.close();
  }
  QSqlDatabase::removeDatabase(q(connection_));
}

std::unique_ptr<LocalDicomStore> LocalDicomStore::open(const std::string& root, std::string* error, std::string* warning) {
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec || !fs::is_directory(root, ec)) {
    *error = "cannot create the local DICOM store '" + root + "': " + ec.message() + "; choose another folder";
    return nullptr;
  }
  std::unique_ptr<LocalDicomStore> store(new LocalDicomStore(root));
  std::string why;
  if (store->openDatabase(&why)) return store;
  // Damaged (or not SQLite at all): keep it for inspection, start again from the folders.
  store.reset();
  const fs::path index = fs::path(root) / "index.sqlite";
  const fs::path aside = fs::path(root) / ("index.sqlite.damaged-" + std::to_string(QDateTime::currentMSecsSinceEpoch()));
  fs::rename(index, aside, ec);
  if (ec) {
    *error = "the store's index '" + index.string() + "' is damaged (" + why + ") and cannot be set aside: " + ec.message();
    return nullptr;
  }
  store.reset(new LocalDicomStore(root));
  if (!store->openDatabase(error) || !store->rebuild(error)) return nullptr;
  if (warning) *warning = "the store's index was damaged (" + why + "); it was kept as '" + aside.string() + "' and rebuilt from the folders";
  return store;
}

bool LocalDicomStore::openDatabase(std::string* error) {
  QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", q(connection_));
  if (!db.isValid()) {
    *error = "Qt's SQLite driver is missing (Debian package libqt6sql6-sqlite)";
    return false;
  }
  db.setDatabaseName(q((fs::path(root_) / "index.sqlite").string()));
  if (!db.open()) {
    *error = db.lastError().text().toStdString();
    return false;
  }
  QSqlQuery query(db);
  if (!query.exec("PRAGMA integrity_check") || !query.next() || query.value(0).toString() != "ok") {
    *error = query.lastError().isValid() ? sqlError(query) : "integrity check failed";
    db.close();
    return false;
  }
  if (!query.exec("CREATE TABLE IF NOT EXISTS series (series_uid TEXT PRIMARY KEY, study_uid TEXT NOT NULL, "
                  "patient_name TEXT, patient_id TEXT, study_date TEXT, study_description TEXT, modality TEXT, "
                  "series_description TEXT, files INTEGER, complete INTEGER, folder TEXT, source TEXT, "
                  "added INTEGER, owned INTEGER)") ||
      !query.exec(QString("PRAGMA user_version = %1").arg(kSchemaVersion))) {
    *error = sqlError(query);
    db.close();
    return false;
  }
  return true;
}

bool LocalDicomStore::upsert(const StoredSeries& st, std::string* error) {
  QSqlQuery query(QSqlDatabase::database(q(connection_)));
  query.prepare("INSERT OR REPLACE INTO series VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (const std::string& v : {st.seriesUid, st.studyUid, st.patientName, st.patientId, st.studyDate, st.studyDescription,
                               st.modality, st.seriesDescription})
    query.addBindValue(q(v));
  query.addBindValue(st.files);
  query.addBindValue(st.complete ? 1 : 0);
  query.addBindValue(q(st.folder));
  query.addBindValue(q(st.source));
  query.addBindValue(static_cast<qlonglong>(st.addedMs));
  query.addBindValue(st.owned ? 1 : 0);
  if (!query.exec()) {
    *error = "cannot update the store's index: " + sqlError(query);
    return false;
  }
  return true;
}

bool LocalDicomStore::addSeries(const std::string& folder, bool complete, const std::string& source, std::string* error) {
  const std::vector<std::string> files = filesIn(folder);
  for (const std::string& f : files) {
    const dicom::DicomFile header = dicom::DicomScanner::readHeader(f);
    if (!header.error.empty() || header.seriesUid.empty()) continue;
    StoredSeries st = fromHeader(header);
    st.files = static_cast<int>(files.size());
    st.complete = complete;
    st.folder = fs::absolute(folder).lexically_normal().string();
    st.source = source;
    st.addedMs = QDateTime::currentMSecsSinceEpoch();
    st.owned = inside(folder, root_);
    return upsert(st, error);
  }
  *error = "'" + folder + "' holds no DICOM file to list";
  return false;
}

bool LocalDicomStore::addFolder(const std::string& folder, const std::string& source, std::string* error) {
  const std::vector<StoredSeries> found = scanFolder(folder, source, error);
  return !found.empty() && add(found, error);
}

std::vector<StoredSeries> LocalDicomStore::scanFolder(const std::string& folder, const std::string& source,
                                                      std::string* error) {
  std::vector<std::string> files;
  if (!dicom::DicomScanner::collectFiles(folder, &files, error)) return {};
  std::map<std::string, std::pair<StoredSeries, std::vector<fs::path>>> bySeries;
  for (const dicom::DicomFile& h : dicom::DicomScanner::readHeaders(files, 2)) {
    if (!h.error.empty() || h.seriesUid.empty()) continue;
    auto& entry = bySeries[h.seriesUid];
    if (entry.second.empty()) entry.first = fromHeader(h);
    entry.second.push_back(fs::path(h.path).parent_path());
  }
  if (bySeries.empty()) {
    *error = "'" + folder + "' holds no DICOM series";
    return {};
  }
  std::vector<StoredSeries> out;
  for (auto& [uid, entry] : bySeries) {
    StoredSeries st = entry.first;
    st.files = static_cast<int>(entry.second.size());
    const bool oneFolder = std::all_of(entry.second.begin(), entry.second.end(), [&](const fs::path& p) { return p == entry.second[0]; });
    st.folder = fs::absolute(oneFolder ? entry.second[0] : fs::path(folder)).lexically_normal().string();
    st.source = source;
    st.addedMs = QDateTime::currentMSecsSinceEpoch();
    st.owned = false;  // imported files stay the user's
    out.push_back(std::move(st));
  }
  return out;
}

bool LocalDicomStore::add(const std::vector<StoredSeries>& series, std::string* error) {
  QSqlDatabase db = QSqlDatabase::database(q(connection_));
  db.transaction();
  for (const StoredSeries& st : series)
    if (!upsert(st, error)) {
      db.rollback();
      return false;
    }
  if (!db.commit()) {
    *error = "cannot update the store's index: " + db.lastError().text().toStdString();
    return false;
  }
  return true;
}

bool LocalDicomStore::contains(const std::string& path) const { return inside(path, root_); }

std::vector<StoredSeries> LocalDicomStore::series() const {
  std::vector<StoredSeries> out;
  QSqlQuery query(QSqlDatabase::database(q(connection_)));
  query.exec("SELECT series_uid, study_uid, patient_name, patient_id, study_date, study_description, modality, "
             "series_description, files, complete, folder, source, added, owned FROM series "
             "ORDER BY study_date DESC, patient_name, study_uid, series_description, series_uid");
  while (query.next()) {
    StoredSeries st;
    st.seriesUid = s(query.value(0));
    st.studyUid = s(query.value(1));
    st.patientName = s(query.value(2));
    st.patientId = s(query.value(3));
    st.studyDate = s(query.value(4));
    st.studyDescription = s(query.value(5));
    st.modality = s(query.value(6));
    st.seriesDescription = s(query.value(7));
    st.files = query.value(8).toInt();
    st.complete = query.value(9).toInt() != 0;
    st.folder = s(query.value(10));
    st.source = s(query.value(11));
    st.addedMs = query.value(12).toLongLong();
    st.owned = query.value(13).toInt() != 0;
    out.push_back(std::move(st));
  }
  return out;
}

bool LocalDicomStore::removeStudy(const std::string& studyUid, std::string* error) {
  for (const StoredSeries& st : series()) {
    if (st.studyUid != studyUid || !st.owned) continue;
    // Only ever below the store's root, whatever the index says.
    if (!inside(st.folder, root_)) continue;
    std::error_code ec;
    fs::remove_all(st.folder, ec);
    if (ec) {
      *error = "cannot delete '" + st.folder + "': " + ec.message();
      return false;
    }
    const fs::path parent = fs::path(st.folder).parent_path();
    if (inside(parent, root_) && fs::is_empty(parent, ec)) fs::remove(parent, ec);
  }
  QSqlQuery query(QSqlDatabase::database(q(connection_)));
  query.prepare("DELETE FROM series WHERE study_uid = ?");
  query.addBindValue(q(studyUid));
  if (!query.exec()) {
    *error = "cannot update the store's index: " + sqlError(query);
    return false;
  }
  return true;
}

bool LocalDicomStore::rebuild(std::string* error) {
  QSqlDatabase db = QSqlDatabase::database(q(connection_));
  QSqlQuery query(db);
  if (!db.transaction() || !query.exec("DELETE FROM series")) {
    *error = "cannot rebuild the store's index: " + sqlError(query);
    return false;
  }
  std::error_code ec;
  std::string ignored;
  for (fs::directory_iterator study(root_, ec), end; !ec && study != end; study.increment(ec)) {
    if (!study->is_directory(ec) || isHidden(study->path())) continue;
    for (fs::directory_iterator series(study->path(), ec), send; !ec && series != send; series.increment(ec))
      if (series->is_directory(ec)) addSeries(series->path().string(), true, "store", &ignored);
  }
  const fs::path incomplete = fs::path(root_) / ".incomplete";
  for (fs::directory_iterator series(incomplete, ec), end; !ec && series != end; series.increment(ec))
    if (series->is_directory(ec)) addSeries(series->path().string(), false, "store", &ignored);
  if (!db.commit()) {
    *error = "cannot rebuild the store's index: " + db.lastError().text().toStdString();
    return false;
  }
  return true;
}

}  // namespace fivrs::store
