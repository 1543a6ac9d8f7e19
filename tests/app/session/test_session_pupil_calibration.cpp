// fivrs-session's "Calibrate eyes" with Pupil Capture: the stand-in (tests/plugins/pupil_standin.py)
// checks hmd-eyes' calibration sequence and payloads as the session sends them on its first
// connection; the session then validates and records start, sent and result. With pupil data
// the tracker is not confident about, the session's own check fails the calibration: shown,
// logged and recorded as eye_calibration_failed (3: too few confident pupil samples).
#include <QElapsedTimer>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "io/recording/SessionReader.h"
#include "plugins/PupilStandIn.h"

using namespace fivrs::pupiltest;

namespace {

bool readUntil(QProcess& session, QByteArray& log, const char* line, int ms) {
  QElapsedTimer waited;
  waited.start();
  while (!log.contains(line) && session.state() == QProcess::Running && waited.elapsed() < ms) {
    session.waitForReadyRead(200);
    log += session.readAll();
  }
  return log.contains(line);
}

// Runs a session against `standIn` until `line` is logged, then ends it the normal way (SIGTERM
// closes the recording cleanly). The session's log in *log; false when the line never came.
bool runUntil(PupilStandIn& standIn, int port, const QString& folder, const char* line, QByteArray* log) {
  QString error;
  if (!standIn.start(&error)) return qWarning("%s", qPrintable(error)), false;
  QProcess session;
  session.setProcessChannelMode(QProcess::MergedChannels);
  session.start(FIVRS_SESSION_BIN, {"--anatomy", "demo:temporal-bone", "--duration", "200", "--record", folder,
                                    "--participant", "p11", "--eye-tracker", QString("pupil://127.0.0.1:%1").arg(port)});
  if (!session.waitForStarted(5000)) return false;
  // Connecting takes seconds (longer under ASan), the calibration 23 s, the validation 20 s.
  const bool seen = readUntil(session, *log, line, 150000);
  session.terminate();
  const bool ended = session.waitForFinished(30000);
  *log += session.readAll();
  return seen && ended && session.exitCode() == 0;
}

QStringList eventKinds(const fivrs::recording::Recording& rec, const QString& prefix) {
  QStringList kinds;
  for (const auto& e : rec.events)
    if (QString::fromStdString(e.kind).startsWith(prefix)) kinds.append(QString::fromStdString(e.kind));
  return kinds;
}

}  // namespace

class TestSessionPupilCalibration : public QObject {
  Q_OBJECT
 private slots:
  void calibratesPupilThenValidates() {
    QTemporaryDir dir;
    const int port = freePort();
    PupilStandIn standIn(port);
    QByteArray log;
    QVERIFY2(runUntil(standIn, port, dir.filePath("rec"), "Eye-tracker validation:", &log), log.constData());
    // The stand-in found the sequence and every payload right: 9 targets, each 90 points
    // (1.5 s settled at 60 Hz) for both eyes.
    // (QTRY: its output is read as events are processed.)
    QTRY_VERIFY_WITH_TIMEOUT(!standIn.lines("calibration ").isEmpty(), 5000);
    QCOMPARE(standIn.lines("calibration "), QStringList{"ok 9 1620"});
    const QStringList notes = standIn.lines("notify ");
    QVERIFY2(notes.size() == 12 && notes[0].startsWith("start_plugin") && notes[11].startsWith("calibration.should_stop"),
             qPrintable(notes.join(" | ")));
    QVERIFY2(log.contains("Eye-tracker calibration sent (9 of 9 targets"), log.constData());
    QVERIFY2(!log.contains("calibration failed"), log.constData());

    const auto rec = fivrs::recording::readRecording(dir.filePath("rec").toStdString());
    QCOMPARE(eventKinds(rec, "eye_calibration"),
             (QStringList{"eye_calibration_start", "eye_calibration_sent", "eye_calibration_result"}));
    for (const auto& e : rec.events)
      if (e.kind == "eye_calibration_sent") QCOMPARE(e.value, std::string("810 reference points"));
  }

  void tooFewConfidentPupilSamplesFailTheCalibration() {
    QTemporaryDir dir;
    const int port = freePort();
    PupilStandIn standIn(port, {"--confidence", "0.3"});
    QByteArray log;
    QVERIFY2(runUntil(standIn, port, dir.filePath("rec"), "Eye-tracker calibration failed", &log), log.constData());
    QVERIFY2(log.contains("only 0 of 9 targets had confident pupil data"), log.constData());
    // Pupil's plugin was still stopped (it would ignore the next calibration otherwise).
    QTRY_VERIFY_WITH_TIMEOUT(!standIn.lines("notify calibration.should_stop").isEmpty(), 3000);
    QVERIFY2(!log.contains("Eye-tracker validation:"), log.constData());

    const auto rec = fivrs::recording::readRecording(dir.filePath("rec").toStdString());
    QCOMPARE(eventKinds(rec, "eye_calibration"), (QStringList{"eye_calibration_start", "eye_calibration_failed"}));
    for (const auto& e : rec.events)
      if (e.kind == "eye_calibration_failed") {
        QCOMPARE(e.number, 3.0);
        QCOMPARE(e.value, std::string("too few confident pupil samples"));
      }
  }
};

QTEST_GUILESS_MAIN(TestSessionPupilCalibration)
#include "test_session_pupil_calibration.moc"
