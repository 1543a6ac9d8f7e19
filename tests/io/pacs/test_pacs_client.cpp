// The PACS client against a real Orthanc the test starts on loopback (OrthancServer.h), filled
// over C-STORE from ../shared/data: echo, find at each level, C-GET and C-MOVE of the MR series
// (the retrieved series loads with the same voxels as the original files), the errors a user
// meets (nothing listening, unknown host, no answer, refused association, unknown move
// destination), and a transfer cut short by killing Orthanc: the partial series is kept apart,
// never shown as whole. Pushes into our storage SCP come from our own client.
#include <QDir>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>

#include "support/DicomTestFiles.h"
#include "support/OrthancServer.h"
#include "io/DataSource.h"
#include "io/Sha256.h"
#include "io/pacs/IncomingFolder.h"
#include "io/pacs/PacsClient.h"
#include "io/pacs/StorageScp.h"

using namespace fivrs;
using namespace fivrs::pacs;
namespace fs = std::filesystem;
using test::filesUnder;
using test::voxelHash;

namespace {

const std::string kMrSeries = std::string(FIVRS_SHARED_DATA_DIR) + "/dicom-mr-series";

int countFiles(const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return 0;
  return int(filesUnder(folder).size());
}

LocalAe ours(uint16_t port = 0) {
  LocalAe l;
  l.aeTitle = "FIVRS";
  l.storagePort = port;
  l.timeoutSeconds = 10;
  return l;
}

}  // namespace

class TestPacsClient : public QObject {
  Q_OBJECT
  std::unique_ptr<test::OrthancServer> orthanc_;
  std::string studyUid_, seriesUid_, originalHash_;

  // A fresh Orthanc holding the MR series.
  std::unique_ptr<test::OrthancServer> startFilled() {
    auto o = std::make_unique<test::OrthancServer>();
    if (!o->start()) return nullptr;
    PacsClient client(o->server(), ours());
    StoreResult sent;
    std::string error;
    if (!client.store(filesUnder(kMrSeries), &sent, &error) || sent.sent != 20) return nullptr;
    return o;
  }

 private slots:
  void initTestCase() {
    if (!test::OrthancServer::installed()) QFAIL("Orthanc is not installed (Debian package orthanc; scripts/install-deps.sh)");
    orthanc_ = startFilled();
    QVERIFY2(orthanc_, "Orthanc did not start or did not take the MR series over C-STORE");
    originalHash_ = voxelHash(kMrSeries);
    QCOMPARE(originalHash_.size(), std::size_t(64));
  }

  void echoAnswers() {
    PacsClient client(orthanc_->server(), ours());
    std::string error;
    QVERIFY2(client.echo(&error), error.c_str());
  }

  void findAtEachLevel() {
    PacsClient client(orthanc_->server(), ours());
    std::string error;
    std::vector<PacsRecord> found;
    PacsQuery q;
    q.level = QueryLevel::Series;  // no study UID: studies first, then their series
    QVERIFY2(client.find(q, &found, &error), error.c_str());
    QCOMPARE(found.size(), std::size_t(1));
    QCOMPARE(found[0].instances, 20);
    QCOMPARE(found[0].modality, std::string("MR"));
    QCOMPARE(found[0].patientId, std::string("123565"));
    QVERIFY(!found[0].studyUid.empty() && !found[0].seriesUid.empty());
    studyUid_ = found[0].studyUid;
    seriesUid_ = found[0].seriesUid;

    q.level = QueryLevel::Study;
    q.patientId = "123565";
    QVERIFY2(client.find(q, &found, &error), error.c_str());
    QCOMPARE(found.size(), std::size_t(1));
    QCOMPARE(found[0].studyUid, studyUid_);
    QCOMPARE(found[0].studyDate, std::string("20010316"));
    q.patientId = "nobody";
    QVERIFY2(client.find(q, &found, &error), error.c_str());
    QVERIFY(found.empty());

    q = {};
    q.level = QueryLevel::Study;
    q.studyDate = "20010101-20010331";
    QVERIFY2(client.find(q, &found, &error), error.c_str());
    QCOMPARE(found.size(), std::size_t(1));
    q.studyDate = "20020101-";
    QVERIFY2(client.find(q, &found, &error), error.c_str());
    QVERIFY(found.empty());

    q = {};
    q.level = QueryLevel::Series;
    q.modality = "CT";
    QVERIFY2(client.find(q, &found, &error), error.c_str());
    QVERIFY(found.empty());

    q = {};
    q.level = QueryLevel::Patient;
    QVERIFY2(client.find(q, &found, &error), error.c_str());
    QCOMPARE(found.size(), std::size_t(1));
    QCOMPARE(found[0].patientId, std::string("123565"));
  }

  void getAndMoveGiveTheSameVoxels() {
    QVERIFY(!studyUid_.empty());
    for (bool move : {false, true}) {
      QTemporaryDir out;
      PacsClient client(orthanc_->server(), ours(orthanc_->ourPort()));
      RetrieveRequest request;
      request.studyUid = studyUid_;
      request.move = move;
      request.outFolder = out.path().toStdString();
      int last = 0, expected = 0;
      request.progress = [&](int received, int total) {
        last = received;
        expected = total;
      };
      const RetrieveResult r = client.retrieve(request);
      QVERIFY2(r.ok, r.error.c_str());
      QCOMPARE(r.files, 20);
      QCOMPARE(r.series.size(), std::size_t(1));
      QVERIFY(r.series[0].complete);
      QCOMPARE(r.series[0].seriesUid, seriesUid_);
      QCOMPARE(last, 20);
      QCOMPARE(expected, 20);
      QCOMPARE(countFiles(request.outFolder + "/" + studyUid_ + "/" + seriesUid_), 20);
      QCOMPARE(r.series[0].folder, request.outFolder + "/" + studyUid_ + "/" + seriesUid_);
      QVERIFY(!fs::exists(request.outFolder + "/.incoming"));
      QCOMPARE(voxelHash(request.outFolder), originalHash_);
    }
  }

  void oneSeriesByItsUid() {
    QTemporaryDir out;
    PacsClient client(orthanc_->server(), ours());
    RetrieveRequest request;
    request.studyUid = studyUid_;
    request.seriesUid = seriesUid_;
    request.outFolder = out.path().toStdString();
    const RetrieveResult r = client.retrieve(request);
    QVERIFY2(r.ok, r.error.c_str());
    QCOMPARE(r.files, 20);
    request.seriesUid = "1.2.3.4.5";
    const RetrieveResult none = client.retrieve(request);
    QVERIFY(!none.ok);
    QVERIFY2(none.error.find("no series") != std::string::npos, none.error.c_str());
  }

  void errorsSayWhatToDo() {
    std::string error;
    // Nothing listens there.
    PacsServer closed{"TESTPACS", "127.0.0.1", test::freePort()};
    QVERIFY(!PacsClient(closed, ours()).echo(&error));
    QVERIFY2(error.find("nothing listens") != std::string::npos && error.find(closed.text()) != std::string::npos, error.c_str());
    // No such host.
    PacsServer nowhere{"TESTPACS", "no-such-host.invalid", 104};
    QVERIFY(!PacsClient(nowhere, ours()).echo(&error));
    QVERIFY2(error.find("unknown host 'no-such-host.invalid'") != std::string::npos, error.c_str());
    // A port that takes the connection and never answers.
    QTcpServer silent;
    QVERIFY(silent.listen(QHostAddress::LocalHost, 0));
    LocalAe quick = ours();
    quick.timeoutSeconds = 1;
    QElapsedTimer t;
    t.start();
    QVERIFY(!PacsClient({"TESTPACS", "127.0.0.1", silent.serverPort()}, quick).echo(&error));
    QVERIFY2(t.elapsed() < 8000, qPrintable(QString::number(t.elapsed())));
    QVERIFY2(error.find("no answer within 1 s") != std::string::npos, error.c_str());
    // The wrong AE title for the server (Orthanc checks the called title here).
    PacsServer wrongTitle = orthanc_->server();
    wrongTitle.aeTitle = "NOTTHEPACS";
    QVERIFY(!PacsClient(wrongTitle, ours()).echo(&error));
    QVERIFY2(error.find("refused the association") != std::string::npos && error.find("NOTTHEPACS") != std::string::npos,
             error.c_str());
    // A C-MOVE to an AE title the server does not know.
    QTemporaryDir out;
    LocalAe stranger = ours(orthanc_->ourPort());
    stranger.aeTitle = "STRANGER";
    RetrieveRequest request;
    request.studyUid = studyUid_;
    request.move = true;
    request.outFolder = out.path().toStdString();
    const RetrieveResult r = PacsClient(orthanc_->server(), stranger).retrieve(request);
    QVERIFY(!r.ok);
    QVERIFY2(r.error.find("STRANGER") != std::string::npos, r.error.c_str());
    QCOMPARE(countFiles(request.outFolder), 0);
    // Bad server text.
    PacsServer parsed;
    QVERIFY(!parsePacsServer("ORTHANC@host", &parsed, &error));
    QVERIFY2(error.find("AET@HOST:PORT") != std::string::npos, error.c_str());
    QVERIFY(!parsePacsServer("A_TITLE_LONGER_THAN_16@h:1", &parsed, &error));
    QVERIFY(!parsePacsServer("ORTHANC@h:70000", &parsed, &error));
    QVERIFY(parsePacsServer("ORTHANC@10.0.0.5:4242", &parsed, &error));
    QCOMPARE(parsed.port, uint16_t(4242));
  }

  void pushesArriveInOurStorageScp() {
    // A scanner pushing to the workstation: our SCP takes the association, and the series moves
    // out of .incoming when the sender released it normally.
    QTemporaryDir root;
    IncomingFolder folder(root.path().toStdString());
    const uint16_t port = test::freePort();
    StorageScp scp(ours(port), folder);
    std::vector<RetrievedSeries> finished;
    std::mutex m;
    scp.setFinishEachAssociation([&](const std::vector<RetrievedSeries>& s) {
      std::lock_guard<std::mutex> lock(m);
      finished.insert(finished.end(), s.begin(), s.end());
    });
    std::string error;
    QVERIFY2(scp.start(&error), error.c_str());
    // The port is ours now: a second SCP on it says so.
    IncomingFolder other(root.path().toStdString());
    StorageScp clash(ours(port), other);
    QVERIFY(!clash.start(&error));
    QVERIFY2(error.find(std::to_string(port)) != std::string::npos, error.c_str());

    PacsClient scanner({"FIVRS", "127.0.0.1", port}, ours());
    QVERIFY2(scanner.echo(&error), error.c_str());
    StoreResult sent;
    QVERIFY2(scanner.store(filesUnder(kMrSeries), &sent, &error), error.c_str());
    QCOMPARE(sent.sent, 20);
    QTRY_VERIFY_WITH_TIMEOUT(([&] { std::lock_guard<std::mutex> lock(m); return !finished.empty() && finished.back().files == 20; })(), 5000);
    scp.stop();
    QVERIFY(finished.back().complete);
    QCOMPARE(voxelHash(root.path().toStdString()), originalHash_);
  }

  void killedMidTransferLeavesTheSeriesIncomplete() {
    for (bool move : {false, true}) {
      auto doomed = startFilled();
      QVERIFY(doomed);
      QTemporaryDir out;
      PacsClient client(doomed->server(), ours(doomed->ourPort()));
      RetrieveRequest request;
      request.studyUid = studyUid_;
      request.move = move;
      request.outFolder = out.path().toStdString();
      request.progress = [&](int received, int) {
        if (received == 5) doomed->kill();
      };
      const RetrieveResult r = client.retrieve(request);
      QVERIFY(!r.ok);
      QVERIFY2(!r.error.empty(), "no error after the server was killed");
      QCOMPARE(r.files, 0);
      QCOMPARE(r.series.size(), std::size_t(1));
      QVERIFY(!r.series[0].complete);
      const int kept = countFiles(request.outFolder + "/.incomplete/" + seriesUid_);
      QVERIFY2(kept >= 5 && kept < 20, qPrintable(QString::number(kept)));
      QCOMPARE(r.series[0].files, kept);
      // Never shown as whole: the folder holds no loadable series.
      QVERIFY(!fs::exists(request.outFolder + "/" + studyUid_));
      QVERIFY(!loadDataSource(request.outFolder).ok());
      // Retrieving again from a live server completes the same folder.
      auto alive = startFilled();
      QVERIFY(alive);
      const RetrieveResult again = PacsClient(alive->server(), ours(alive->ourPort())).retrieve(request);
      QVERIFY2(again.ok, again.error.c_str());
      QCOMPARE(voxelHash(request.outFolder), originalHash_);
      QVERIFY(!fs::exists(request.outFolder + "/.incomplete/" + seriesUid_));
    }
  }

  void cleanupTestCase() { orthanc_.reset(); }
};

QTEST_GUILESS_MAIN(TestPacsClient)
#include "test_pacs_client.moc"
