// The Metrics dock with two synthetic sessions (Xvfb): one line per session in the time charts,
// bars per session and segment, a summary column per session, the selected session's strokes,
// and CSV / JSON exports that parse back to what the metrics say.
#include <QAbstractBarSeries>
#include <QBarSet>
#include <QChart>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineSeries>
#include <QListWidget>
#include <QPainter>
#include <QPushButton>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "ReplayFixtures.h"
#include "app/MetricsDock.h"
#include "io/recording/SessionReader.h"
#include "io/replay/RecordingMetrics.h"
#include "support/GuiTestMain.h"

using namespace fivrs;
using fivrs::sim::MetricsInput;

namespace {

// Back and forth along x (`legs` strokes of 20 mm at `speed` mm/s) while drilling: removals
// every 5 ms, alternately bone and facial nerve every `nerveEvery`-th, a force pushing along the
// drill axis that rises with the stroke.
MetricsInput synthetic(int legs, double speed, int nerveEvery) {
  MetricsInput in;
  in.segmentNames = {"Bone", "Facial nerve", "Sigmoid sinus"};
  in.segmentCritical = {false, true, true};
  in.voxelVolumeMm3 = 0.008;
  in.burrChanges = {{0.0, sim::Burr{4.0, sim::BurrType::Cutting}}};
  const double legTime = 20.0 / speed;
  const int n = int(std::lround(legs * legTime * 1000));
  for (int i = 0; i <= n; ++i) {
    const double t = i * 1e-3;
    const double phase = std::fmod(t, 2 * legTime) / legTime;
    const double x = 20.0 * (phase <= 1.0 ? phase : 2.0 - phase);
    in.poseTime.push_back(t);
    in.drillPosition.push_back({x, 0, 0});
    in.drillAxis.push_back({0, 0, 1});
    in.forceTime.push_back(t);
    in.force.push_back({0, 0, 0.5 + 0.05 * x});
    if (i % 5 == 0) {
      in.removalTime.push_back(t);
      in.removalSegment.push_back(i % (5 * nerveEvery) == 0 ? 1 : 0);
    }
  }
  if (legs > 2) in.burrChanges.push_back({2 * legTime, sim::Burr{2.0, sim::BurrType::Diamond}});
  return in;
}

QStringList csvLines(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll()).split('\n');
}

}  // namespace

class TestMetricsDock : public QObject {
  Q_OBJECT
 private slots:
  void twoSessionsSideBySide() {
    MetricsDock dock;
    dock.resize(560, 640);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    QVERIFY(!dock.exportCsvButton()->isEnabled());

    const MetricsInput a = synthetic(3, 20.0, 50), b = synthetic(4, 40.0, 20);
    const auto ma = sim::computeSessionMetrics(a), mb = sim::computeSessionMetrics(b);
    QCOMPARE(ma.strokeCount(), std::size_t(3));
    QCOMPARE(mb.strokeCount(), std::size_t(4));
    dock.addSession("trainee, day 1", ma, a);
    dock.addSession("expert", mb, b);
    QCOMPARE(dock.sessionCount(), 2);
    QVERIFY(dock.exportCsvButton()->isEnabled());

    // Charts: a line per session (thinned out to at most 2000 points), a bar set per session.
    QCOMPARE(dock.forceChart()->series().size(), 2);
    QCOMPARE(dock.speedChart()->series().size(), 2);
    auto* force = qobject_cast<QLineSeries*>(dock.forceChart()->series()[0]);
    QVERIFY(force && force->count() > 100 && force->count() <= 2000);
    QCOMPARE(force->name(), QString("trainee, day 1"));
    auto* bars = qobject_cast<QAbstractBarSeries*>(dock.removalChart()->series().value(0));
    QVERIFY(bars);
    QCOMPARE(bars->count(), 2);
    QCOMPARE(bars->barSets()[0]->count(), 2);  // Bone and Facial nerve; nothing from the sinus

    // Tables: a column per session; the selected (latest) session's strokes.
    QCOMPARE(dock.summaryTable()->columnCount(), 2);
    QVERIFY(dock.summaryTable()->rowCount() >= 14);
    QCOMPARE(dock.summaryTable()->item(6, 1)->text(), QString("4"));  // strokes
    QCOMPARE(dock.strokeTable()->rowCount(), 4);
    dock.sessionList()->setCurrentRow(0);
    QCOMPARE(dock.strokeTable()->rowCount(), 3);

    // Exports, parsed back.
    QTemporaryDir dir;
    QString error;
    const QString csv = dir.filePath("metrics.csv"), json = dir.filePath("metrics.json");
    QVERIFY2(dock.exportCsv(csv, &error), qPrintable(error));
    QVERIFY2(dock.exportJson(json, &error), qPrintable(error));
    const QStringList lines = csvLines(csv);
    QCOMPARE(lines.value(0), QString("metric,\"trainee, day 1\",expert"));
    QVERIFY(lines.contains(QString("stroke_count,3,4")));
    const int strokeHeader = int(lines.indexOf(QRegularExpression("^session,stroke,.*")));
    QVERIFY(strokeHeader > 0);
    QCOMPARE(lines.value(strokeHeader - 1), QString());  // the empty line between the sections
    QCOMPARE(lines.mid(strokeHeader + 1).filter(QRegularExpression("^\\S")).size(), 7);

    QFile jf(json);
    QVERIFY(jf.open(QIODevice::ReadOnly));
    const QJsonArray sessions = QJsonDocument::fromJson(jf.readAll()).object()["sessions"].toArray();
    QCOMPARE(sessions.size(), 2);
    const QJsonObject expert = sessions[1].toObject()["metrics"].toObject();
    QCOMPARE(sessions[1].toObject()["label"].toString(), QString("expert"));
    QCOMPARE(expert["stroke_count"].toInt(), 4);
    QCOMPARE(expert["strokes"].toArray().size(), 4);
    QCOMPARE(expert["path_length_mm"].toDouble(), mb.pathLengthMm);
    QCOMPARE(expert["critical_violations"].toInt(), int(mb.criticalViolations));
    QVERIFY(expert["removed"].toObject().contains("Facial nerve"));

    QVERIFY(!dock.exportJson(dir.filePath("no/such/folder/m.json"), &error));
    QVERIFY(error.contains("no/such/folder"));

    // A screenshot of every tab, for a person to look at.
    const QString shots = qEnvironmentVariable("FIVRS_METRICS_SHOTS", "/tmp");
    QImage sheet(dock.width() * 2, dock.height() * 2, QImage::Format_RGB32);
    sheet.fill(Qt::white);
    QPainter painter(&sheet);
    for (int t = 0; t < dock.tabs()->count(); ++t) {
      dock.tabs()->setCurrentIndex(t);
      QTest::qWait(50);
      const QImage shot = dock.grab().toImage();
      painter.drawImage((t % 2) * dock.width(), (t / 2) * dock.height(), shot);
      if (t == 1) QVERIFY(shot.save(shots + "/metrics_dock.png"));
    }
    painter.end();
    QVERIFY(sheet.save(shots + "/metrics_dock_tabs.png"));

    dock.clear();
    QCOMPARE(dock.sessionCount(), 0);
    QCOMPARE(dock.forceChart()->series().size(), 0);
    QCOMPARE(dock.summaryTable()->columnCount(), 0);
    QCOMPARE(dock.strokeTable()->rowCount(), 0);
  }

  // Eye tracking: fixation count, mean fixation, blinks and dwell per segment as summary rows,
  // only once a session has gaze, "–" for the sessions without.
  void gazeSummaryWhenASessionHasGaze() {
    MetricsDock dock;
    const MetricsInput plain = synthetic(2, 20.0, 50);
    dock.addSession("no tracker", sim::computeSessionMetrics(plain), plain);
    const auto rowOf = [&](const QString& title) {
      for (int r = 0; r < dock.summaryTable()->rowCount(); ++r)
        if (dock.summaryTable()->verticalHeaderItem(r)->text() == title) return r;
      return -1;
    };
    QCOMPARE(rowOf("Fixations"), -1);

    MetricsInput withGaze = synthetic(2, 20.0, 50);
    // Two fixations of 0.5 s at 100 Hz, a 150-ms blink between them.
    for (int n = 0; n < 115; ++n) {
      sim::GazeSample g;
      g.time = n * 0.01;
      g.normX = n < 65 ? 0.3 : 0.7;
      g.normY = 0.5;
      g.confidence = (n >= 50 && n < 65) ? 0.0 : 0.9;
      withGaze.gaze.push_back(g);
    }
    // The segmentation camera saw bone on the left, the facial nerve on the right.
    withGaze.gazeSegment = [](double, double x, double) { return x < 0.5 ? 0 : 1; };
    const sim::SessionMetrics m = sim::computeSessionMetrics(withGaze);
    QVERIFY(m.gaze && m.gaze->fixations.size() == 2);
    dock.addSession("with tracker", m, withGaze);
    const int fixations = rowOf("Fixations"), mean = rowOf("Mean fixation (s)"), blinks = rowOf("Blinks");
    QVERIFY(fixations >= 0 && mean >= 0 && blinks >= 0);
    QCOMPARE(dock.summaryTable()->item(fixations, 0)->text(), QString("–"));
    QCOMPARE(dock.summaryTable()->item(fixations, 1)->text(), QString("2"));
    QCOMPARE(dock.summaryTable()->item(mean, 1)->text(), QString("0.49"));
    QCOMPARE(dock.summaryTable()->item(blinks, 1)->text(), QString("1"));
    const int bone = rowOf("Dwell: Bone (s)"), nerve = rowOf("Dwell: Facial nerve (s)");
    QVERIFY(bone >= 0 && nerve >= 0);
    QCOMPARE(dock.summaryTable()->item(bone, 0)->text(), QString("–"));
    // Dwell counts each valid sample until the next valid one (at most 0.1 s): the blink adds 0.1 s.
    QCOMPARE(dock.summaryTable()->item(bone, 1)->text(), QString("0.59"));
    QCOMPARE(dock.summaryTable()->item(nerve, 1)->text(), QString("0.49"));  // the last sample has no next
  }

  void reportOfTheSelectedRecordedSession() {
    QTemporaryDir dir;
    auto block = test::writeBlockAnatomy((dir.path() + "/block.seg.nrrd").toStdString());
    test::RecordOptions o;
    o.folder = (dir.path() + "/rec").toStdString();
    test::recordSession(*block, o);
    const recording::Recording rec = recording::readRecording(o.folder);
    const MetricsInput input = recording::metricsInput(rec);
    MetricsDock dock;
    dock.addSession("synthetic", sim::computeSessionMetrics(synthetic(2, 20.0, 4)), synthetic(2, 20.0, 4));
    QVERIFY(!dock.reportButton()->isEnabled());  // not read from a recording: nothing to report on
    dock.addSession("P07", sim::computeSessionMetrics(input), input, QString::fromStdString(o.folder));
    QVERIFY(dock.reportButton()->isEnabled());
    const QString pdf = dir.path() + "/report.pdf";
    QString error;
    QStringList notes;
    QVERIFY2(dock.writeReport(pdf, {}, &error, &notes), qPrintable(error));
    QVERIFY2(notes.isEmpty(), qPrintable(notes.join("; ")));
    QFile f(pdf);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.read(5) == "%PDF-");
    dock.sessionList()->setCurrentRow(0);
    QVERIFY(!dock.reportButton()->isEnabled());
    QVERIFY(!dock.writeReport(dir.path() + "/other.pdf", {}, &error));
    QVERIFY(error.contains("recording"));
  }
};

FIVRS_GUI_TEST_MAIN(TestMetricsDock)
#include "test_metrics_dock.moc"
