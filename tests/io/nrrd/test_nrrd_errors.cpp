// Lying and broken headers: every one is an error that names the file and says what is wrong,
// never a crash or a huge allocation.
#include "NrrdTest.h"
#include "io/nrrd/NrrdDataReader.h"
#include "io/nrrd/NrrdReader.h"

using namespace fivrs;
using namespace nrrdtest;

namespace {
const std::string kMagic = "NRRD0004\n";

std::vector<std::uint8_t> pattern(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>((i * 7919u) >> 3);
  return v;
}

QByteArray bytes(const std::vector<std::uint8_t>& v) {
  return QByteArray(reinterpret_cast<const char*>(v.data()), static_cast<int>(v.size()));
}
}  // namespace

void TestNrrd::hugeSizesAreRefused() {
  const std::string path = writeFixture(tmp_, "huge.nrrd",
                                        kMagic + "type: int16\ndimension: 3\nsizes: 99999 99999 99999\n"
                                                 "encoding: raw\nendian: little\n\n",
                                        pattern(1000));
  const LoadResult r = readNrrd(path);
  QVERIFY(!r.ok());
  qInfo("  %s", r.error.c_str());
  QVERIFY2(r.error.rfind(path + ": header declares 99999x99999x99999 int16 (1.9 PB) but ", 0) == 0, r.error.c_str());
  QVERIFY2(r.error.find("1000 bytes of raw data") != std::string::npos, r.error.c_str());
  QVERIFY2(r.error.find("the file is truncated or the header is wrong") != std::string::npos, r.error.c_str());
}

void TestNrrd::lyingHeadersGiveErrors_data() {
  QTest::addColumn<QByteArray>("file");
  QTest::addColumn<QString>("expected");
  const std::string raw3 = "type: short\ndimension: 3\nsizes: 10 10 10\nendian: little\n";
  auto row = [](const char* name, const std::string& text, const std::vector<std::uint8_t>& payload,
                const char* expected) {
    QTest::newRow(name) << (QByteArray::fromStdString(text) + bytes(payload)) << QString(expected);
  };
  const auto full = pattern(2000);
  auto half = gzip(full);
  half.resize(half.size() / 2);
  row("truncated raw", kMagic + raw3 + "encoding: raw\n\n", pattern(500), "only 500 bytes of raw data follow the header");
  row("truncated gzip", kMagic + raw3 + "encoding: gzip\n\n", half, "ends after");
  row("gzip longer than declared", kMagic + "type: uchar\ndimension: 1\nsizes: 10\nencoding: gzip\n\n", gzip(pattern(30)),
      "decodes to more than the 10 bytes");
  row("gzip cannot expand that far", kMagic + "type: float\ndimension: 3\nsizes: 1000 1000 1000\nencoding: gzip\n\n",
      gzip(pattern(100)), "can expand to at most");
  row("not gzip data", kMagic + raw3 + "encoding: gzip\n\n", pattern(2000), "does not hold gzip data");
  row("corrupt gzip", kMagic + raw3 + "encoding: gzip\n\n",
      [&] { auto g = gzip(full); g[10] = 0x07; return g; }(), "corrupt");  // final block of invalid type 3
  row("truncated bzip2", kMagic + raw3 + "encoding: bzip2\n\n", {'B', 'Z', 'h', '9', '1', 'A', 'Y'}, "ends after");
  row("garbage after the magic", kMagic + "\x01\x02\xff\xfe\x80 garbage\n\n", pattern(100), "binary bytes");
  row("not a field line", kMagic + "this is not a field\ntype: uchar\n\n", {}, "neither 'field: value'");
  row("missing sizes", kMagic + "type: uchar\ndimension: 3\nencoding: raw\n\n", pattern(100), "no 'sizes' field");
  row("unknown type", kMagic + "type: quaternion\ndimension: 1\nsizes: 4\nencoding: raw\n\n", pattern(100),
      "unknown voxel type 'quaternion'");
  row("64-bit type", kMagic + "type: int64\ndimension: 1\nsizes: 4\nencoding: raw\n\n", pattern(100), "64-bit");
  row("dimension mismatch", kMagic + "type: uchar\ndimension: 3\nsizes: 10 10\nencoding: raw\n\n", pattern(100),
      "has 2 numbers but 'dimension' is 3");
  row("directions mismatch",
      kMagic + "type: uchar\ndimension: 3\nsizes: 2 2 2\nspace: LPS\nspace directions: (1,0,0) (0,1,0)\nencoding: raw\n\n",
      pattern(8), "one '(x,y,z)' or 'none' per axis");
  row("bad vector", kMagic + "type: uchar\ndimension: 1\nsizes: 2\nspace: LPS\nspace directions: (1,0)\nencoding: raw\n\n",
      pattern(8), "not a vector of 3 numbers");
  row("negative size", kMagic + "type: uchar\ndimension: 1\nsizes: -4\nencoding: raw\n\n", pattern(8), "positive whole number");
  row("no encoding", kMagic + "type: uchar\ndimension: 1\nsizes: 4\n\n", pattern(8), "no 'encoding' field");
  row("byte skip -5", kMagic + "type: uchar\ndimension: 1\nsizes: 4\nencoding: raw\nbyte skip: -5\n\n", pattern(8),
      "byte skip: -5' is invalid");
  row("line skip past the end", kMagic + "type: uchar\ndimension: 1\nsizes: 1\nencoding: raw\nline skip: 5\n\n",
      pattern(8), "passes the end");
  row("duplicate field", kMagic + "type: uchar\ntype: short\n\n", {}, "appears twice");
  row("not NRRD at all", "P5\n10 10\n255\n", pattern(100), "not a NRRD file");
  row("empty file", "", {}, "not a NRRD file");
  row("missing data file", kMagic + "type: uchar\ndimension: 1\nsizes: 4\nencoding: raw\ndata file: nowhere.raw\n", {},
      "cannot open data file");
  row("raw data that is gzip", kMagic + "type: uchar\ndimension: 1\nsizes: 4\nencoding: raw\ndata file: zipped.bin\n", {},
      "is gzip-compressed but the header says 'encoding: raw'");
  row("vector image", kMagic + "type: uchar\ndimension: 4\nsizes: 3 2 2 2\nkinds: RGB-color domain domain domain\n"
                               "encoding: raw\n\n", pattern(24), "3 components per voxel");
  row("too many spatial axes", kMagic + "type: uchar\ndimension: 4\nsizes: 2 2 2 2\nencoding: raw\n\n", pattern(16),
      "4 spatial axes");
  row("seg label too big", kMagic + "type: ushort\ndimension: 1\nsizes: 2\nencoding: raw\nendian: little\n"
                                    "Segment0_ID:=a\nSegment0_Name:=a\n\n", {1, 0, 0x2c, 1}, "8-bit label layer");
  row("bad printf pattern", kMagic + "type: uchar\ndimension: 2\nsizes: 1 2\nencoding: raw\ndata file: f%s.raw 0 1 1\n",
      {}, "other than %d");
  row("ascii too short", kMagic + "type: uchar\ndimension: 1\nsizes: 5\nencoding: ascii\n\n1 2 3 4" + std::string(20, ' '),
      {}, "ends after 4 of the 5");
  row("ascii cannot hold it", kMagic + "type: uchar\ndimension: 1\nsizes: 5\nencoding: ascii\n\n1 2 3 4\n", {},
      "room for at most 4 numbers");
  row("ascii too long", kMagic + "type: uchar\ndimension: 1\nsizes: 2\nencoding: ascii\n\n1 2 3\n", {}, "more numbers");
}

void TestNrrd::lyingHeadersGiveErrors() {
  QFETCH(QByteArray, file);
  QFETCH(QString, expected);
  writeFixture(tmp_, "zipped.bin", "", gzip(pattern(4)));
  const std::string path = writeFixture(tmp_, "lying.nrrd", file.toStdString());
  const LoadResult r = readNrrd(path);
  QVERIFY(!r.ok());
  QVERIFY(r.datasets.empty());
  qInfo("  %s", r.error.c_str());
  QVERIFY2(r.error.rfind(path + ": ", 0) == 0, r.error.c_str());
  QVERIFY2(r.error.find(expected.toStdString()) != std::string::npos, r.error.c_str());
  // One line, as INTERFACES.md's error style wants... except values the file itself quoted.
  QVERIFY2(r.error.find('\n') == std::string::npos, r.error.c_str());
}

void TestNrrd::memoryCapIsEnforced() {
  // bzip2 has no useful expansion bound, so only the memory check stands between a lying
  // header and a terabyte allocation.
  const std::string path = writeFixture(tmp_, "terabyte.nrrd",
                                        kMagic + "type: uchar\ndimension: 3\nsizes: 100000 100000 100\nencoding: bzip2\n\n",
                                        {'B', 'Z', 'h', '9', 0x31, 0x41, 0x59, 0x26});
  const LoadResult r = readNrrd(path);
  QVERIFY(!r.ok());
  qInfo("  %s", r.error.c_str());
  QVERIFY2(r.error.find("needs 1.0 TB of memory but only") != std::string::npos, r.error.c_str());
  QVERIFY(availableMemoryBytes() > 0);
  QCOMPARE(formatByteCount(999), std::string("999 bytes"));
  QCOMPARE(formatByteCount(1999940000000000ull), std::string("1.9 PB"));
}
