// The local DICOM store's index on real files (the MR series of ../shared/data, copied into a
// temporary store as a retrieval leaves it): listed across restarts, imports listed where they
// are, deleting a study deletes only the store's own files, a damaged index is set aside and
// rebuilt from the folders, incomplete series stay marked so.
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>

#include "io/store/LocalDicomStore.h"

using namespace fivrs::store;
namespace fs = std::filesystem;

namespace {

const std::string kMrSeries = std::string(FIVRS_SHARED_DATA_DIR) + "/dicom-mr-series";
const std::string kStudy = "0.0.0.0.2.8811.20010413115754.12432";
const std::string kSeries = "0.0.0.0.3.8811.2.20010413115754.12432";

// The series as a retrieval files it: ROOT/<study>/<series>/ (or ROOT/.incomplete/<series>/).
std::string placeSeries(const std::string& root, bool complete, int files = 20) {
  const fs::path to = complete ? fs::path(root) / kStudy / kSeries : fs::path(root) / ".incomplete" / kSeries;
  fs::create_directories(to);
  std::vector<fs::path> all;
  for (const auto& e : fs::directory_iterator(kMrSeries))
    if (e.is_regular_file()) all.push_back(e.path());
  std::sort(all.begin(), all.end());
  for (int i = 0; i < files && i < int(all.size()); ++i) fs::copy_file(all[i], to / all[i].filename());
  return to.string();
}

}  // namespace

class TestLocalDicomStore : public QObject {
  Q_OBJECT
 private slots:
  void listsReceivedSeriesAcrossRestarts() {
    QTemporaryDir root;
    const std::string r = root.path().toStdString();
    const std::string folder = placeSeries(r, true);
    std::string error;
    {
      auto store = LocalDicomStore::open(r, &error);
      QVERIFY2(store, error.c_str());
      QVERIFY(store->series().empty());
      QVERIFY2(store->addSeries(folder, true, "pacs TESTPACS@127.0.0.1:104", &error), error.c_str());
    }
    auto again = LocalDicomStore::open(r, &error);
    QVERIFY2(again, error.c_str());
    const auto list = again->series();
    QCOMPARE(list.size(), std::size_t(1));
    QCOMPARE(list[0].seriesUid, kSeries);
    QCOMPARE(list[0].studyUid, kStudy);
    QCOMPARE(list[0].patientId, std::string("123565"));
    QCOMPARE(list[0].modality, std::string("MR"));
    QCOMPARE(list[0].studyDate, std::string("20010316"));
    QCOMPARE(list[0].files, 20);
    QVERIFY(list[0].complete);
    QVERIFY(list[0].owned);
    QCOMPARE(list[0].source, std::string("pacs TESTPACS@127.0.0.1:104"));
    QCOMPARE(fs::path(list[0].folder), fs::path(folder));
    QVERIFY(list[0].addedMs > 0);
  }

  void deletingAStudyDeletesOnlyTheStoresFiles() {
    QTemporaryDir root;
    const std::string r = root.path().toStdString();
    std::string error;
    auto store = LocalDicomStore::open(r, &error);
    QVERIFY2(store, error.c_str());
    // An import: listed where it is, never deleted with the entry.
    QVERIFY2(store->addFolder(kMrSeries, "import", &error), error.c_str());
    auto list = store->series();
    QCOMPARE(list.size(), std::size_t(1));
    QVERIFY(!list[0].owned);
    QCOMPARE(list[0].files, 20);
    QCOMPARE(fs::path(list[0].folder), fs::absolute(kMrSeries).lexically_normal());
    QVERIFY2(store->removeStudy(kStudy, &error), error.c_str());
    QVERIFY(store->series().empty());
    QCOMPARE(std::distance(fs::directory_iterator(kMrSeries), fs::directory_iterator()), 20L);

    // Received: the files go with the study, and the emptied study folder too.
    const std::string folder = placeSeries(r, true);
    QVERIFY2(store->addSeries(folder, true, "pacs", &error), error.c_str());
    QVERIFY2(store->removeStudy(kStudy, &error), error.c_str());
    QVERIFY(!fs::exists(folder));
    QVERIFY(!fs::exists(fs::path(r) / kStudy));
    QVERIFY(fs::exists(fs::path(r) / "index.sqlite"));
    QVERIFY(store->series().empty());
  }

  void aDamagedIndexIsRebuiltFromTheFolders() {
    QTemporaryDir root;
    const std::string r = root.path().toStdString();
    placeSeries(r, false, 7);  // a retrieval cut short
    std::string error, warning;
    {
      auto store = LocalDicomStore::open(r, &error);
      QVERIFY2(store, error.c_str());
    }
    {
      std::ofstream(fs::path(r) / "index.sqlite", std::ios::binary | std::ios::trunc) << std::string(5000, 'x');
    }
    auto store = LocalDicomStore::open(r, &error, &warning);
    QVERIFY2(store, error.c_str());
    QVERIFY2(warning.find("damaged") != std::string::npos, warning.c_str());
    bool kept = false;
    for (const auto& e : fs::directory_iterator(r)) kept |= e.path().filename().string().rfind("index.sqlite.damaged-", 0) == 0;
    QVERIFY(kept);
    const auto list = store->series();
    QCOMPARE(list.size(), std::size_t(1));
    QVERIFY(!list[0].complete);  // never shown as whole
    QCOMPARE(list[0].files, 7);
  }

  void errorsNameTheFolder() {
    QTemporaryDir root;
    std::string error;
    auto store = LocalDicomStore::open(root.path().toStdString(), &error);
    QVERIFY2(store, error.c_str());
    const std::string empty = root.filePath("empty").toStdString();
    fs::create_directories(empty);
    QVERIFY(!store->addSeries(empty, true, "pacs", &error));
    QVERIFY2(error.find(empty) != std::string::npos, error.c_str());
    QVERIFY(!store->addFolder(root.filePath("missing").toStdString(), "import", &error));
    QVERIFY2(error.find("missing") != std::string::npos, error.c_str());
    // A store root that cannot be a folder (a file is in the way).
    const std::string file = root.filePath("file").toStdString();
    std::ofstream(file) << "x";
    QVERIFY(!LocalDicomStore::open(file + "/store", &error));
    QVERIFY2(error.find(file) != std::string::npos, error.c_str());
  }
};

QTEST_GUILESS_MAIN(TestLocalDicomStore)
#include "test_local_dicom_store.moc"
