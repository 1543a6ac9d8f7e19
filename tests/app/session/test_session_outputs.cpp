// fivrs-session's outputs as the trainee sees them, from the process itself under Xvfb: the
// desktop window, and the HMD frame (both eyes side by side, lens pre-distortion: dark outer
// corners, the eyes differing by the stereo parallax), with the recording cameras writing
// /vision_data (stereo pair, exact segment colours, depth).
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <set>

#include <H5Cpp.h>

#include "support/GuiTestMain.h"

namespace {

QByteArray runSession(const QStringList& args, int* exitCode) {
  QProcess p;
  p.setProcessChannelMode(QProcess::MergedChannels);
  p.start(FIVRS_SESSION_BIN, QStringList{"--anatomy", "demo:temporal-bone"} + args);
  p.waitForFinished(180000);
  *exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  return p.readAll();
}

double meanLevel(const QImage& img, QRect r) {
  double sum = 0;
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x) sum += qGray(img.pixel(x, y));
  return sum / (r.width() * r.height());
}

}  // namespace

class TestSessionOutputs : public QObject {
  Q_OBJECT
 private slots:
  void windowOutputRenders() {
    QTemporaryDir dir;
    int rc = 0;
    const QByteArray log = runSession({"--output", "window", "--frames", "3", "--screenshot", dir.filePath("w.png")}, &rc);
    QVERIFY2(rc == 0, log.constData());
    const QImage img(dir.filePath("w.png"));
    QVERIFY(!img.isNull());
    QVERIFY(img.width() >= 640 && img.height() >= 400);
    // The anatomy in the middle: many colours, not a blank frame.
    std::set<QRgb> colours;
    for (int y = img.height() / 3; y < 2 * img.height() / 3; y += 3)
      for (int x = img.width() / 3; x < 2 * img.width() / 3; x += 3) colours.insert(img.pixel(x, y));
    QVERIFY2(colours.size() > 200, qPrintable(QString::number(colours.size())));
  }

  void hmdOutputIsSideBySideAndLensCorrected() {
    QTemporaryDir dir;
    int rc = 0;
    const QByteArray log = runSession({"--output", "hmd", "--frames", "3", "--screenshot", dir.filePath("h.png"),
                                       "--record", dir.filePath("rec"), "--cameras", "10", "--camera-compression", "deflate"},
                                      &rc);
    QVERIFY2(rc == 0, log.constData());
    QVERIFY2(log.contains("preview"), log.constData());  // Xvfb's screen is not a headset panel: said so
    const QImage img(dir.filePath("h.png"));
    QVERIFY(!img.isNull());
    const int w = img.width(), h = img.height();
    QVERIFY2(std::abs(double(w) / h - 2880.0 / 1600.0) < 0.02, qPrintable(QString("%1x%2").arg(w).arg(h)));  // the Vive Pro panel's aspect
    const QImage left = img.copy(0, 0, w / 2, h), right = img.copy(w / 2, 0, w / 2, h);
    // Outside the lens field: black corners on the outer side of each eye.
    QVERIFY(meanLevel(left, QRect(0, 0, w / 24, h / 12)) < 8);
    QVERIFY(meanLevel(right, QRect(w / 2 - w / 24, h - h / 12, w / 24, h / 12)) < 8);
    // Inside: the anatomy, seen from two eyes.
    double diff = 0;
    for (int y = 0; y < h; y += 2)
      for (int x = 0; x < w / 2; x += 2) diff += std::abs(qGray(left.pixel(x, y)) - qGray(right.pixel(x, y)));
    QVERIFY(diff / ((h / 2) * (w / 4)) > 1.0);
    QVERIFY(meanLevel(left, QRect(w / 8, h / 3, w / 4, h / 3)) > 20);

    // The cameras went into the recording: all four images per frame, at 640x480.
    QDir rec(dir.filePath("rec"));
    const QStringList files = rec.entryList({"*.h5"});
    QCOMPARE(files.size(), 1);
    H5::H5File f(rec.filePath(files[0]).toStdString(), H5F_ACC_RDONLY);
    H5::Group g = f.openGroup("/vision_data/continuous_data");
    hsize_t dims[4] = {};
    g.openDataSet("time").getSpace().getSimpleExtentDims(dims);
    const hsize_t frames = dims[0];
    QVERIFY(frames >= 1);
    for (const char* name : {"l_img", "r_img", "segm"}) {
      H5::DataSpace s = g.openDataSet(name).getSpace();
      QCOMPARE(s.getSimpleExtentNdims(), 4);
      s.getSimpleExtentDims(dims);
      QCOMPARE(dims[0], frames);
      QCOMPARE(dims[1], hsize_t(480));
      QCOMPARE(dims[2], hsize_t(640));
      QCOMPARE(dims[3], hsize_t(3));
    }
    g.openDataSet("depth").getSpace().getSimpleExtentDims(dims);
    QCOMPARE(dims[0], frames);
    // ... compressed as asked: [shuffle, deflate].
    const H5::DSetCreatPropList create = g.openDataSet("l_img").getCreatePlist();
    QCOMPARE(create.getNfilters(), 2);
    unsigned flags = 0, config = 0;
    size_t nValues = 0;
    char name[64];
    QCOMPARE(create.getFilter(1, flags, nValues, nullptr, sizeof name, name, config), H5Z_FILTER_DEFLATE);
  }
};

FIVRS_GUI_TEST_MAIN(TestSessionOutputs)
#include "test_session_outputs.moc"
