// The session report (app/report) on a real recording of the real simulation: what it says
// (closest approach and warnings of the critical structure, metrics against references) and the
// PDF as a person sees it (pdftoppm pages: text where the metrics are, the removed-volume picture
// in colour); the removed-volume view's labels.
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

#include "../ReplayFixtures.h"
#include "app/report/RemovedVolumePictures.h"
#include "app/report/ReportContent.h"
#include "app/report/SessionReport.h"
#include "core/RemovedVolume.h"
#include "io/recording/SessionReader.h"
#include "io/replay/ExpertReference.h"
#include "io/replay/RecordingMetrics.h"

using namespace fivrs;

namespace {

// Pages of `pdf` as images (pdftoppm from poppler-utils), in order.
QList<QImage> pages(const QString& pdf, const QString& folder) {
  QProcess p;
  p.start("pdftoppm", {"-r", "50", "-png", pdf, folder + "/page"});
  if (!p.waitForFinished(60000) || p.exitCode() != 0) return {};
  QList<QImage> out;
  for (const QString& f : QDir(folder).entryList({"page*.png"}, QDir::Files, QDir::Name)) out << QImage(folder + "/" + f);
  return out;
}

QString pdfText(const QString& pdf) {
  QProcess p;
  p.start("pdftotext", {"-layout", pdf, "-"});
  p.waitForFinished(60000);
  return QString::fromUtf8(p.readAllStandardOutput());
}

// Share of pixels that are not (nearly) white.
double inked(const QImage& image) {
  long n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) n += image.pixelColor(x, y).lightness() < 230;
  return double(n) / double(image.width() * image.height());
}

}  // namespace

class TestSessionReport : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString recording_, references_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    const std::string anatomy = (dir_.path() + "/block.seg.nrrd").toStdString();
    auto block = test::writeBlockAnatomy(anatomy);
    test::RecordOptions o;
    o.folder = (dir_.path() + "/rec").toStdString();
    test::recordSession(*block, o);
    recording_ = dir_.path() + "/rec";
    // Two reference sessions: the same scenario without the undo, and without the second pass.
    for (int i = 0; i < 2; ++i) {
      test::RecordOptions r;
      r.folder = (dir_.path() + "/refs/s" + QString::number(i)).toStdString();
      r.undoAt = i == 0 ? -1.0 : 1.0;
      test::recordSession(*block, r);
    }
    references_ = dir_.path() + "/refs";
  }

  void contentHasTheClosestApproachAndTheWarnings() {
    const recording::Recording rec = recording::readRecording(recording_.toStdString());
    const auto metrics = sim::computeSessionMetrics(recording::metricsInput(rec));
    const report::ReportContent c = report::buildReportContent(rec, metrics);
    QCOMPARE(c.participant, std::string("P07"));
    QCOMPARE(c.structures.size(), std::size_t(1));
    const report::StructureSummary& nerve = c.structures.front();
    QCOMPARE(nerve.name, std::string("Facial nerve"));
    // The second pass ends 1.2 mm below the bar's lowest voxel centres; there the 2 mm burr is
    // changed for a 4 mm one (drill off), whose surface then reaches 0.8 mm into the bar.
    QVERIFY2(nerve.closestMm > -0.8 - 0.125 && nerve.closestMm < -0.3, qPrintable(QString::number(nerve.closestMm)));
    QVERIFY2(nerve.closestAtS >= 3.8 && nerve.closestAtS < 4.5, qPrintable(QString::number(nerve.closestAtS)));
    QVERIFY(nerve.warnings >= 1);
    QVERIFY(!c.events.empty());
    for (const report::CriticalEvent& e : c.events) {
      QCOMPARE(e.structure, std::string("Facial nerve"));
      if (e.what == "warning") QVERIFY(e.closestMm >= nerve.closestMm - 1e-6);
    }
    // The closest approach is the recorded series' minimum.
    double best = 1e9;
    for (std::size_t r = 0; r < rec.criticalDistance.time.size(); ++r) best = std::min(best, double(rec.criticalDistance.at(r, 0)));
    QCOMPARE(nerve.closestMm, best);
    QCOMPARE(c.series.size(), std::size_t(3));
    for (const report::Series& s : c.series) QVERIFY2(!s.time.empty(), s.title.c_str());
  }

  void referencesGiveEachMetricARange() {
    const recording::Recording rec = recording::readRecording(recording_.toStdString());
    report::ReportContent c = report::buildReportContent(rec, sim::computeSessionMetrics(recording::metricsInput(rec)));
    std::vector<sim::SessionMetrics> refs;
    for (const std::string& s : report::findSessions(references_.toStdString()))
      refs.push_back(sim::computeSessionMetrics(recording::metricsInput(recording::readRecording(s))));
    QCOMPARE(refs.size(), std::size_t(2));
    report::addReferences(c, refs);
    QCOMPARE(c.referenceSessions, std::size_t(2));
    for (const report::MetricRow& m : c.metrics) {
      QVERIFY2(m.reference.has_value(), m.name.c_str());
      QVERIFY(m.reference->min <= m.reference->median && m.reference->median <= m.reference->max);
      QCOMPARE(m.reference->sessions, std::size_t(2));
    }
  }

  void removedVolumeViewLabelsRemovedAndIntactVoxels() {
    const recording::Recording rec = recording::readRecording(recording_.toStdString());
    const report::RemovedView removedView = report::removedVolumeOf(rec);
    const auto& view = removedView.dataset;
    const auto& segs = view->segmentation->segments();
    // Bone (removed), Facial nerve (removed), Facial nerve (intact), Intact anatomy.
    QCOMPARE(segs.size(), std::size_t(4));
    QCOMPARE(segs[1].color, (RemovedVolumeStyle{}.violationColor));
    const auto counts = view->segmentation->voxelCounts();
    const auto anatomy = recording::loadRecordedAnatomy(rec);
    const auto removed = recording::removedMaskAt(rec, anatomy->geometry());
    std::size_t removedCount = 0;
    for (uint8_t r : removed) removedCount += r != 0;
    QVERIFY(removedCount > 100);
    // The pictures look at the removed voxels: their box, on the stroke through the block's face.
    QVERIFY(!removedView.removed.empty());
    QCOMPARE(removedView.removed.lo[0], 0);
    QVERIFY(removedView.removed.hi[0] < anatomy->geometry().dims[0] - 1);
    QCOMPARE(counts.size(), std::size_t(4));  // per segment, in table order
    QCOMPARE(counts[0] + counts[1], removedCount);
    QCOMPARE(counts[0] + counts[1] + counts[2] + counts[3], anatomy->geometry().voxelCount());
  }

  void thePdfReadsAsAReport() {
    if (QStandardPaths::findExecutable("pdftoppm").isEmpty()) QSKIP("pdftoppm (poppler-utils) is not installed");
    const QString pdf = dir_.path() + "/report.pdf";
    report::ReportRequest request;
    request.recording = recording_.toStdString();
    request.references = references_.toStdString();
    request.out = pdf.toStdString();
    const report::ReportOutcome outcome = report::writeSessionReport(request);
    QVERIFY2(outcome.ok, outcome.error.c_str());
    for (const std::string& w : outcome.warnings) qWarning("%s", w.c_str());
    QVERIFY(outcome.warnings.empty());  // under Xvfb the pictures render

    QTemporaryDir pagesDir;
    const QList<QImage> images = pages(pdf, pagesDir.path());
    QCOMPARE(images.size(), 3);
    for (const QImage& page : images) QVERIFY(inked(page) > 0.01);  // none blank
    // The removed-volume pictures on the third page: two renders across the page's width (their
    // background alone covers a fifth of it), where a page of text and tables inks a few percent.
    QVERIFY2(inked(images[2]) > 0.15, qPrintable(QString::number(inked(images[2]))));
    QVERIFY(inked(images[0]) < 0.1);

    const QString text = pdfText(pdf);
    for (const char* expected : {"P07", "block.seg.nrrd", "Path length", "Reference", "Facial nerve", "warning",
                                 "Force on the burr", "Distance to the nearest critical structure"})
      QVERIFY2(text.contains(expected), expected);
    // The final product against the two references' cavity, as metrics --reference computes it.
    recording::ExpertReferenceBuilder experts;
    for (const std::string& s : report::findSessions(references_.toStdString())) experts.add(recording::readRecording(s), s);
    const sim::FinalProductScore score =
        recording::finalProductOf(recording::readRecording(recording_.toStdString()), *experts.reference(), "refs");
    QVERIFY(score.dice > 0 && score.dice < 1);
    QCOMPARE(score.closestCriticalMm.size(), std::size_t(1));
    const QRegularExpression dice("Dice with the expert cavity\\s+" + QRegularExpression::escape(QString::number(score.dice, 'f', 3)));
    QVERIFY2(text.contains(dice), qPrintable(text));
    QVERIFY(text.simplified().contains("2 reference session(s) on this anatomy"));
    QVERIFY(text.contains("Closest approach: Facial nerve"));
  }

  void badInputSaysWhatIsWrong() {
    report::ReportRequest request;
    request.recording = (dir_.path() + "/nothing-here").toStdString();
    request.out = (dir_.path() + "/x.pdf").toStdString();
    report::ReportOutcome o = report::writeSessionReport(request);
    QVERIFY(!o.ok);
    QVERIFY2(QString::fromStdString(o.error).contains("nothing-here"), o.error.c_str());
    QVERIFY(!QFile::exists(dir_.path() + "/x.pdf"));
    request.recording = recording_.toStdString();
    request.references = (dir_.path() + "/block.seg.nrrd").toStdString();
    o = report::writeSessionReport(request);
    QVERIFY(!o.ok);
    QVERIFY2(QString::fromStdString(o.error).contains("not a folder of recordings"), o.error.c_str());
  }
};

QTEST_MAIN(TestSessionReport)
#include "test_session_report.moc"
