// Nothing is overwritten; an unwritable folder or a full disk is reported, never blocks the
// simulation, and never damages what was written; bad files give errors that name them.
#include <QFile>
#include <QTemporaryDir>

#include <fstream>
#include <map>
#include <sstream>

#include "RecordingTest.h"
#include "RecordingTestUtil.h"
#include "io/recording/Hdf5Util.h"
#include "io/recording/RecordingFileReader.h"
#include "io/recording/SessionReader.h"

using namespace fivrs;
using namespace fivrs::rectest;

namespace {
QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

std::map<std::string, std::string> readReport(const QString& path) {
  std::map<std::string, std::string> out;
  std::ifstream in(path.toStdString());
  std::string line;
  while (std::getline(in, line)) {
    const auto space = line.find(' ');
    if (space != std::string::npos) out[line.substr(0, space)] = line.substr(space + 1);
  }
  return out;
}
}  // namespace

void TestRecording::neverOverwrites() {
  QTemporaryDir dir;
  const QString folder = dir.path();
  // Someone else's file with the name the session would take first.
  {
    QFile f(folder + "/same_0000.h5");
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("not ours");
  }
  SyntheticOptions so;
  so.seconds = 1.0;
  const SyntheticSession s = SyntheticSession::make(so);
  recording::RecorderOptions ro;
  ro.folder = folder.toStdString();
  ro.sessionId = "same";
  const RecordResult first = recordSession(s, ro);
  QVERIFY2(first.error.empty(), first.error.c_str());
  QCOMPARE(first.sessionId, std::string("same-2"));
  const RecordResult second = recordSession(s, ro);
  QCOMPARE(second.sessionId, std::string("same-3"));
  QCOMPARE(readAll(folder + "/same_0000.h5"), QByteArray("not ours"));
  QCOMPARE(h5Files(folder), QStringList({"same-2_0000.h5", "same-3_0000.h5", "same_0000.h5"}));
  // The folder now holds two sessions (and a foreign file): the reader asks which one.
  try {
    recording::readRecording(folder.toStdString());
    QFAIL("a folder with two sessions must not be read as one");
  } catch (const std::runtime_error& e) {
    QVERIFY2(std::string(e.what()).find("same-2, same-3") != std::string::npos, e.what());
  }
  const recording::Recording r = recording::readRecording(folder.toStdString(), "same-3");
  QCOMPARE(r.drillPoses.size(), s.states.size());
  QCOMPARE(recording::listSessions(folder.toStdString()), std::vector<std::string>({"same-2", "same-3"}));
}

void TestRecording::unwritableFolderKeepsDraining() {
  QTemporaryDir dir;
  // A folder below a regular file cannot be created, not even by root.
  QFile blocker(dir.path() + "/file");
  QVERIFY(blocker.open(QIODevice::WriteOnly));
  blocker.close();
  SyntheticOptions so;
  so.seconds = 20.0;  // 20k states: more than the state ring holds, so the producer needs the drain
  const SyntheticSession s = SyntheticSession::make(so);
  std::vector<std::string> told;
  recording::RecorderOptions ro;
  ro.folder = (dir.path() + "/file/rec").toStdString();
  ro.batchSeconds = 5.0;
  ro.onError = [&](const std::string& m) { told.push_back(m); };
  const RecordResult r = recordSession(s, ro);
  QVERIFY(!r.started);
  QVERIFY(r.pushed);  // never blocked the producer
  QVERIFY(!told.empty());
  QCOMPARE(told.back(), r.error);
  QVERIFY2(r.error.find(ro.folder) != std::string::npos, r.error.c_str());
  // Everything drained was dropped and counted (+1: the first burr, which had no file either).
  QCOMPARE(r.stats.dropped,
           uint64_t(s.states.size() + s.removals.size() + s.restorations.size() + s.events.size() + 1));
  QVERIFY(r.files.empty());
  QVERIFY(!QFileInfo::exists(QString::fromStdString(ro.folder)));
}

void TestRecording::diskFullKeepsWrittenFilesIntact() {
  QTemporaryDir dir;
  const QString folder = dir.path() + "/full";
  QVERIFY(QDir().mkpath(folder));
  QProcess child;
  child.start(QString::fromStdString(selfPath()), {"--child-diskfull", folder, QString::number(2 << 20)});
  QVERIFY(child.waitForFinished(60000));
  QCOMPARE(child.exitStatus(), QProcess::NormalExit);
  QCOMPARE(child.exitCode(), 0);
  auto report = readReport(folder + "/report.txt");
  QCOMPARE(report["drained"], std::string("1"));  // the producer was never blocked
  QVERIFY2(report["errors"] != "0", report["error"].c_str());
  QVERIFY(report["callbacks"] != "0");
  QVERIFY2(report["error"].find("full_0002.h5") != std::string::npos, report["error"].c_str());
  QVERIFY2(report["error"].find("File too large") != std::string::npos ||
               report["error"].find("errno") != std::string::npos,
           report["error"].c_str());
  QVERIFY(std::stoull(report["dropped"]) > 0);

  // Files 0 and 1 (closed before the failure) and 3 (after it) are complete; 2 opens and holds
  // what was flushed before the disk filled.
  QCOMPARE(h5Files(folder), QStringList({"full_0000.h5", "full_0001.h5", "full_0002.h5", "full_0003.h5"}));
  const recording::Recording r = recording::readRecording(folder.toStdString());
  QCOMPARE(r.files.size(), std::size_t(4));
  bool gapReported = false;
  for (const std::string& w : r.warnings) gapReported |= w.find("event_index jumps") != std::string::npos;
  QVERIFY(gapReported);
  std::size_t before4s = 0, after6s = 0;
  for (const recording::PoseSample& p : r.drillPoses) {
    before4s += p.time < 4.0;
    after6s += p.time >= 6.0;
  }
  QCOMPARE(before4s, std::size_t(800));  // 200 Hz, nothing lost before the failure
  QCOMPARE(after6s, std::size_t(400));   // and recording resumed with the next file
  for (const std::string& f : r.files) {
    recording::QuietHdf5Errors quiet;
    bool interrupted = false;
    recording::openRecordingFile(f, &interrupted);
  }
}

void TestRecording::readerErrorsNameTheFile() {
  QTemporaryDir dir;
  const std::string junk = dir.path().toStdString() + "/junk.h5";
  std::ofstream(junk) << "this is not HDF5";
  try {
    recording::readRecording(junk);
    QFAIL("junk was read");
  } catch (const std::runtime_error& e) {
    QVERIFY2(std::string(e.what()).rfind(junk, 0) == 0, e.what());
  }
  // HDF5, but not a recording.
  const std::string other = dir.path().toStdString() + "/other.h5";
  {
    H5::H5File f(other, H5F_ACC_TRUNC);
    f.createGroup("/metadata");
  }
  try {
    recording::readRecording(other);
    QFAIL("a non-recording was read");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    QVERIFY2(what.rfind(other, 0) == 0 && what.find("schema") != std::string::npos, e.what());
  }
  // A recording with a dataset of the wrong shape.
  SyntheticOptions so;
  so.seconds = 0.5;
  recording::RecorderOptions ro;
  ro.folder = dir.path().toStdString() + "/bad";
  ro.sessionId = "bad";
  const RecordResult r = recordSession(SyntheticSession::make(so), ro);
  {
    H5::H5File f(r.files[0], H5F_ACC_RDWR);
    const std::string g = "/physics_data/continuous_data/high_frequency_poses/burr_pose";
    f.unlink(g + "/pose");
    const hsize_t dims[2] = {0, 6};
    f.createDataSet(g + "/pose", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(2, dims));
  }
  try {
    recording::readRecording(ro.folder);
    QFAIL("a wrong shape was read");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    QVERIFY2(what.rfind(r.files[0], 0) == 0 && what.find("burr_pose/pose") != std::string::npos, e.what());
  }
  try {
    recording::readRecording(dir.path().toStdString() + "/nothing");
    QFAIL("a missing path was read");
  } catch (const std::runtime_error& e) {
    QVERIFY(std::string(e.what()).find("nothing") != std::string::npos);
  }
}
