// SIGKILL at any moment: every file opens afterwards (here through the C++ reader, and through
// h5py when python3-h5py is there), and at most the last second is lost.
#include <QTemporaryDir>

#include <signal.h>

#include <chrono>

#include "RecordingTest.h"
#include "RecordingTestUtil.h"
#include "io/recording/SessionReader.h"

using namespace fivrs;
using namespace fivrs::rectest;

namespace {
bool haveH5py() {
  return QProcess::execute("/usr/bin/python3", {"-c", "import h5py"}) == 0;
}
}  // namespace

void TestRecording::sigkillLosesAtMostOneSecond() {
  const bool h5py = haveH5py();
  if (!h5py) qWarning("python3-h5py missing: the kill test checks the files with the C++ reader only");
  // Kill times chosen to fall in the first file, just after a batch boundary, and mid-file.
  const double killAt[] = {1.3, 3.15, 4.7};
  for (double at : killAt) {
    QTemporaryDir dir;
    const QString folder = dir.path() + "/killed";
    QProcess child;
    startRecordingChild(child, folder, 60.0, 3.0);
    if (QTest::currentTestFailed()) return;
    const auto zero = std::chrono::steady_clock::now();  // the child's simulation time 0, about
    std::this_thread::sleep_until(zero + std::chrono::duration<double>(at));
    ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
    QVERIFY(child.waitForFinished(10000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);

    const QStringList files = h5Files(folder);
    QVERIFY(!files.isEmpty());
    const recording::Recording r = recording::readRecording(folder.toStdString());
    QCOMPARE(r.files.size(), std::size_t(files.size()));
    QVERIFY2(r.endTime() >= at - 1.0, qPrintable(QString("killed at %1 s, recording ends at %2 s").arg(at).arg(r.endTime())));
    for (std::size_t n = 1; n < r.drillPoses.size(); ++n)
      QVERIFY(r.drillPoses[n].time > r.drillPoses[n - 1].time);  // no fill rows, no gaps in order
    for (std::size_t n = 0; n < r.removals.size(); ++n) QCOMPARE(r.removals[n].eventIndex, uint64_t(n));
    if (h5py) {
      QProcess py;
      py.start("/usr/bin/python3", {QString(FIVRS_RECORDING_TEST_DIR) + "/check_recording.py", "--killed", folder,
                                    "--min-seconds", QString::number(at - 1.0)});
      QVERIFY(py.waitForFinished(60000));
      QVERIFY2(py.exitCode() == 0, py.readAllStandardOutput().constData());
    }
  }
}
