// fivrs-cli render (INTERFACES.md): flags, one-line errors with exit code 2, and the PNG it writes
// through the same scene code as the 3D view. Runs the command in-process.
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>

#include <iostream>
#include <sstream>

#include "ImageCompare.h"
#include "app/cli/RenderCommand.h"

namespace {

struct Run {
  int rc = -1;
  std::string err;
};

Run render(const std::vector<std::string>& args) {
  std::ostringstream captured;
  std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
  Run r;
  r.rc = runRender(args);
  std::cerr.rdbuf(old);
  r.err = captured.str();
  return r;
}

double meanDiff(const QString& a, const QString& b) {
  return fivrs::test::compareImages(QImage(a), QImage(b)).meanAbsDiff;
}

const char* kDemo = "demo:temporal-bone?spacing=0.5";

}  // namespace

class TestRenderCommand : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  std::string out(const char* name) { return QDir(dir_.path()).filePath(name).toStdString(); }

 private slots:
  void badUsageIsOneErrorLine_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("no path") << QStringList{"--out", "x.png"} << "PATH";
    QTest::newRow("no out") << QStringList{kDemo} << "--out";
    QTest::newRow("value missing") << QStringList{kDemo, "--out"} << "--out needs a value";
    QTest::newRow("bad size") << QStringList{kDemo, "--out", "x.png", "--size", "10x10"} << "--size";
    QTest::newRow("size text") << QStringList{kDemo, "--out", "x.png", "--size", "big"} << "WxH";
    QTest::newRow("smoothing range") << QStringList{kDemo, "--out", "x.png", "--smoothing", "7"} << "--smoothing";
    QTest::newRow("smoothing text") << QStringList{kDemo, "--out", "x.png", "--smoothing", "2.5"} << "--smoothing";
    QTest::newRow("shadows") << QStringList{kDemo, "--out", "x.png", "--shadows", "yes"} << "on or off";
    QTest::newRow("preset") << QStringList{kDemo, "--out", "x.png", "--preset", "nope"} << "temporal-bone";
    QTest::newRow("mode") << QStringList{kDemo, "--out", "x.png", "--mode", "mip"} << "--mode";
    QTest::newRow("crop") << QStringList{kDemo, "--out", "x.png", "--crop", "0,1,0,1,0.5"} << "--crop";
    QTest::newRow("crop order") << QStringList{kDemo, "--out", "x.png", "--crop", "0.6,0.2,0,1,0,1"} << "--crop";
    QTest::newRow("unknown option") << QStringList{kDemo, "--out", "x.png", "--frobnicate", "1"} << "unknown option '--frobnicate'";
    QTest::newRow("two paths") << QStringList{kDemo, "other", "--out", "x.png"} << "one PATH";
    QTest::newRow("missing file") << QStringList{"/nonexistent/scan.nrrd", "--out", "x.png"} << "/nonexistent/scan.nrrd";
  }
  void badUsageIsOneErrorLine() {
    QFETCH(QStringList, args);
    QFETCH(QString, mentions);
    std::vector<std::string> a;
    for (const QString& s : args) a.push_back(s.toStdString());
    const Run r = render(a);
    QCOMPARE(r.rc, 2);
    QVERIFY2(r.err.rfind("error: ", 0) == 0, r.err.c_str());
    QCOMPARE(std::count(r.err.begin(), r.err.end(), '\n'), 1L);
    QVERIFY2(QString::fromStdString(r.err).contains(mentions), r.err.c_str());
  }

  void unwritableOutput() {
    const Run r = render({kDemo, "--out", "/nonexistent-dir/x.png", "--size", "64x64"});
    QCOMPARE(r.rc, 2);
    QVERIFY(QString::fromStdString(r.err).contains("/nonexistent-dir/x.png"));
  }

  void writesThePng() {
    const std::string png = out("demo.png");
    const Run r = render({kDemo, "--out", png, "--size", "160x120"});
    QVERIFY2(r.rc == 0, r.err.c_str());
    const QImage img(QString::fromStdString(png));
    QCOMPARE(img.size(), QSize(160, 120));
    // The anatomy covers a good part of the frame (not just the background gradient).
    const std::string bg = out("bg.png");
    QCOMPARE(render({kDemo, "--out", bg, "--size", "160x120", "--crop", "0,0.01,0,0.01,0,0.01"}).rc, 0);
    QVERIFY(fivrs::test::compareImages(img, QImage(QString::fromStdString(bg)), 30).fractionDiffering > 0.1);
  }

  void flagsChangeThePicture() {
    auto shot = [&](const char* name, std::vector<std::string> extra) {
      std::vector<std::string> a{kDemo, "--out", out(name), "--size", "128x128"};
      a.insert(a.end(), extra.begin(), extra.end());
      const Run r = render(a);
      if (r.rc != 0) qWarning("%s", r.err.c_str());
      return QString::fromStdString(out(name));
    };
    const QString s0 = shot("s0.png", {"--smoothing", "0", "--shadows", "off"});
    const QString s3 = shot("s3.png", {"--smoothing", "3", "--shadows", "off"});
    const QString sh = shot("sh.png", {"--smoothing", "0", "--shadows", "on"});
    const QString fivrs = shot("f3.png", {"--smoothing", "3", "--shadows", "off", "--smoothing-method", "fivrs"});
    const QString dvr = shot("dvr.png", {"--preset", "bone"});
    const QString matcap = shot("mc.png", {"--lighting", "matcap", "--background", "black"});
    const QString turned = shot("az.png", {"--azimuth", "90"});
    const QString def = shot("def.png", {});
    QVERIFY(meanDiff(s0, s3) > 0.5);
    // The demo is convex from the front, so its cast shadows are small; the real anatomy below
    // shows them properly.
    QVERIFY(meanDiff(s0, sh) > 0.05);
    QVERIFY(meanDiff(s3, fivrs) < 0.3);  // the two smoothing methods look the same
    QVERIFY(meanDiff(def, dvr) > 1.0);
    QVERIFY(meanDiff(def, matcap) > 1.0);
    QVERIFY(meanDiff(def, turned) > 1.0);
  }

  void realFivrsAnatomy() {
    const QString adf = QStringLiteral(FIVRS_SHARED_DATA_DIR "/fivrs-ear3-171/ADF/volume_171.yaml");
    if (!QFileInfo::exists(adf)) QSKIP("the FIVRS ear3 data set is not there");
    // What the acceptance check asks, at a quarter of its pixels.
    const std::string a = out("ear_s0.png"), b = out("ear_s3.png"), c = out("ear_sh.png");
    QCOMPARE(render({adf.toStdString(), "--out", a, "--size", "256x256", "--smoothing", "0", "--shadows", "off"}).rc, 0);
    QCOMPARE(render({adf.toStdString(), "--out", b, "--size", "256x256", "--smoothing", "3", "--shadows", "off"}).rc, 0);
    QCOMPARE(render({adf.toStdString(), "--out", c, "--size", "256x256", "--smoothing", "0", "--shadows", "on"}).rc, 0);
    const double smoothing = meanDiff(QString::fromStdString(a), QString::fromStdString(b));
    const double shadows = meanDiff(QString::fromStdString(a), QString::fromStdString(c));
    qInfo("ear3 at 256x256: smoothing changes %.2f, shadows %.2f (mean abs diff)", smoothing, shadows);
    QVERIFY(smoothing > 0.5);
    QVERIFY(shadows > 0.5);
    // A preset asks for the CT, which a label-only file does not have: it still renders labels.
    QCOMPARE(render({adf.toStdString(), "--out", out("ear_dvr.png"), "--size", "64x64", "--preset", "bone"}).rc, 0);
  }
};

QTEST_GUILESS_MAIN(TestRenderCommand)
#include "test_render_command.moc"
