// The instructor's mirror transport (app/session/MirrorFrame.h): frames written by the session
// read back whole through the shared memory, the newest one wins, a frame larger than the
// segment is refused, and a reader of a segment that holds no frame yet gets none.
#include <QDateTime>
#include <QtTest>

#include <cstdlib>

#include <vector>

#include "app/session/MirrorFrame.h"

using namespace fivrs::session;

namespace {
std::vector<uchar> pattern(int w, int h, int stride, int seed) {
  std::vector<uchar> px(std::size_t(stride) * h, 0xee);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w * 3; ++x) px[std::size_t(y) * stride + x] = uchar((x * 7 + y * 13 + seed) & 0xff);
  return px;
}
}  // namespace

class TestMirrorFrame : public QObject {
  Q_OBJECT
 private slots:
  void framesReadBackWhole() {
    const QString key = QStringLiteral("fivrs-test-mirror-%1").arg(QCoreApplication::applicationPid());
    MirrorWriter writer;
    QString error;
    QVERIFY2(writer.create(key, 64 * 48 * 3, &error), qPrintable(error));
    MirrorReader reader;
    QVERIFY2(reader.attach(key, &error), qPrintable(error));
    MirrorImage image;
    QVERIFY(!reader.read(&image));  // nothing written yet

    // Rows with padding (a QImage's bytesPerLine): the segment holds them packed.
    const auto a = pattern(40, 30, 40 * 3 + 8, 1);
    QVERIFY(writer.write(40, 30, a.data(), 40 * 3 + 8, 1.5));
    const auto b = pattern(64, 48, 64 * 3, 2);
    QVERIFY(writer.write(64, 48, b.data(), 64 * 3, 2.0));
    QVERIFY(reader.read(&image));
    QCOMPARE(image.seq, uint64_t(2));
    QCOMPARE(image.width, 64);
    QCOMPARE(image.height, 48);
    QCOMPARE(image.timeS, 2.0);
    // Stamped with the wall clock when written (the reader's delay is measured against it).
    QVERIFY(std::abs(QDateTime::currentMSecsSinceEpoch() - image.wallMs) < 5000);
    QCOMPARE(image.rgb, QByteArray(reinterpret_cast<const char*>(b.data()), int(b.size())));

    QVERIFY(writer.write(40, 30, a.data(), 40 * 3 + 8, 3.0));
    QVERIFY(reader.read(&image));
    QCOMPARE(image.seq, uint64_t(3));
    for (int y = 0; y < 30; ++y)
      QCOMPARE(image.rgb.mid(y * 120, 120), QByteArray(reinterpret_cast<const char*>(&a[std::size_t(y) * 128]), 120));

    const auto big = pattern(65, 48, 65 * 3, 3);
    QVERIFY(!writer.write(65, 48, big.data(), 65 * 3, 4.0));  // larger than the segment
    QVERIFY(reader.read(&image));
    QCOMPARE(image.seq, uint64_t(3));
  }

  void attachingToNothingSaysSo() {
    MirrorReader reader;
    QString error;
    QVERIFY(!reader.attach("fivrs-test-mirror-that-does-not-exist", &error));
    QVERIFY(error.contains("fivrs-test-mirror-that-does-not-exist"));
  }
};

QTEST_GUILESS_MAIN(TestMirrorFrame)
#include "test_mirror_frame.moc"
