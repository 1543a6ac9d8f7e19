// The render-baseline helper: a matching image passes, a different one fails and leaves its
// actual and difference images, and a missing baseline fails (it used to be written and skipped,
// which let a renamed baseline pass forever).
#include <QTemporaryDir>
#include <QtTest>

#include "ImageCompare.h"

using fivrs::test::BaselineResult;
using fivrs::test::compareWithBaseline;

class TestImageCompare : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    // Updating would write the images this test makes over a real baseline.
    if (qEnvironmentVariable("FIVRS_UPDATE_BASELINES") == QLatin1String("1"))
      QSKIP("FIVRS_UPDATE_BASELINES=1: the helper's own test does not run while baselines are rewritten");
  }

  void missingBaselineFails() {
    QImage image(16, 16, QImage::Format_RGB32);
    image.fill(Qt::red);
    const QString name = "no_such_baseline_" + QString::number(QCoreApplication::applicationPid());
    const BaselineResult r = compareWithBaseline(image, name);
    QCOMPARE(r.status, BaselineResult::Missing);
    QVERIFY2(r.message.contains("no baseline") && r.message.contains("FIVRS_UPDATE_BASELINES=1"), qPrintable(r.message));
    QVERIFY2(!QFile::exists(r.baselinePath), "a missing baseline is not written into the source tree");
  }

  void matchAndMismatch() {
    // A baseline of the real folder: the smallest one there, compared with itself and with a
    // changed copy.
    QDir dir(QStringLiteral(FIVRS_BASELINE_DIR));
    const QStringList pngs = dir.entryList({"*.png"}, QDir::Files, QDir::Size | QDir::Reversed);
    QVERIFY(!pngs.isEmpty());
    const QString name = QFileInfo(pngs.first()).completeBaseName();
    QImage same(dir.filePath(pngs.first()));
    QVERIFY(!same.isNull());
    QCOMPARE(compareWithBaseline(same, name).status, BaselineResult::Match);
    QImage changed = same.convertToFormat(QImage::Format_RGB32);
    changed.fill(Qt::magenta);
    const BaselineResult r = compareWithBaseline(changed, name);
    QCOMPARE(r.status, BaselineResult::Mismatch);
    QVERIFY2(r.message.contains("actual image saved as"), qPrintable(r.message));
    QCOMPARE(compareWithBaseline(changed.scaled(3, 3), name).status, BaselineResult::Mismatch);
    QCOMPARE(compareWithBaseline(QImage(), name).status, BaselineResult::Error);
  }
};

QTEST_GUILESS_MAIN(TestImageCompare)
#include "test_image_compare.moc"
