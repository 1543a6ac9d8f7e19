// gzip payloads through both decoders: libdeflate's whole-buffer inflate (payloads that compress
// at least 8:1, as labelmaps do) and zlib's streaming one (the rest, and every error). Both give
// the same voxels for single and concatenated members and zlib-wrapped data, and a damaged payload
// gets the streaming decoder's error whichever path saw it first.
#include <zlib.h>

#include "NrrdTest.h"
#include "io/nrrd/NrrdCompression.h"
#include "io/nrrd/NrrdReader.h"

using namespace fivrs;
using namespace nrrdtest;

namespace {
const std::string kMagic = "NRRD0004\n";

// A 32^3 labelmap: runs of labels that compress far beyond 8:1 (the whole-buffer path).
std::vector<std::uint8_t> labels() {
  std::vector<std::uint8_t> v(32 * 32 * 32);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::uint8_t>((i / 700) % 5);
  return v;
}

// Noise that compresses worse than 8:1 (the streaming path).
std::vector<std::uint8_t> noise() {
  std::vector<std::uint8_t> v(32 * 32 * 32);
  std::uint32_t x = 12345;
  for (auto& b : v) b = static_cast<std::uint8_t>((x = x * 1664525u + 1013904223u) >> 24);
  return v;
}

std::vector<std::uint8_t> zlibWrapped(const std::vector<std::uint8_t>& data) {
  uLongf n = compressBound(static_cast<uLong>(data.size()));
  std::vector<std::uint8_t> out(n);
  compress2(out.data(), &n, data.data(), static_cast<uLong>(data.size()), 6);
  out.resize(n);
  return out;
}

// gzip members of `data` cut at the given offsets, concatenated (as pigz or `cat a.gz b.gz` make).
std::vector<std::uint8_t> members(const std::vector<std::uint8_t>& data, const std::vector<std::size_t>& cuts) {
  std::vector<std::uint8_t> out;
  std::size_t from = 0;
  for (std::size_t k = 0; k <= cuts.size(); ++k) {
    const std::size_t to = k < cuts.size() ? cuts[k] : data.size();
    const auto m = gzip(std::vector<std::uint8_t>(data.begin() + long(from), data.begin() + long(to)));
    out.insert(out.end(), m.begin(), m.end());
    from = to;
  }
  return out;
}

std::vector<std::uint8_t> operator+(std::vector<std::uint8_t> a, const std::vector<std::uint8_t>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

QByteArray bytes(const std::vector<std::uint8_t>& v) {
  return QByteArray(reinterpret_cast<const char*>(v.data()), static_cast<int>(v.size()));
}

const std::string kHeader = kMagic + "type: uchar\ndimension: 3\nsizes: 32 32 32\nencoding: gzip\n\n";
}  // namespace

void TestNrrd::wholeInflateDecodesMembers() {
  const auto data = labels();
  std::vector<std::uint8_t> out(data.size());
  auto whole = [&](const std::vector<std::uint8_t>& in, std::size_t outLen) {
    std::fill(out.begin(), out.end(), 0xAB);
    return inflateWhole(in.data(), in.size(), out.data(), outLen);
  };
  QVERIFY(whole(gzip(data), data.size()) && out == data);
  QVERIFY(whole(members(data, {1000, 20000}), data.size()) && out == data);
  QVERIFY(whole(zlibWrapped(data), data.size()) && out == data);
  QVERIFY(whole(gzip(data) + std::vector<std::uint8_t>{0, 0, 0, 0}, data.size()) && out == data);  // ignored tail
  // Anything else is left to the streaming decoder.
  QVERIFY(!whole(gzip(data), data.size() - 1));                                  // longer than the buffer
  QVERIFY(!whole(gzip(std::vector<std::uint8_t>(data.begin(), data.begin() + 20000)), data.size()));  // shorter
  QVERIFY(!whole(gzip(data) + gzip({1, 2, 3}), data.size()));                   // a member beyond the size
  auto cut = gzip(data);
  cut.resize(cut.size() - 5);
  QVERIFY(!whole(cut, data.size()));                                             // truncated trailer
  auto crc = gzip(data);
  crc[crc.size() - 6] ^= 0x55;
  QVERIFY(!whole(crc, data.size()));                                             // CRC-32 mismatch
}

void TestNrrd::gzipPayloadsLoad_data() {
  QTest::addColumn<QByteArray>("payload");
  QTest::addColumn<bool>("compressible");
  const auto l = labels(), n = noise();
  QTest::newRow("one member") << bytes(gzip(l)) << true;
  QTest::newRow("three members") << bytes(members(l, {5, 17000})) << true;
  QTest::newRow("empty member first") << bytes(members(l, {0})) << true;
  QTest::newRow("zlib wrapper") << bytes(zlibWrapped(l)) << true;
  QTest::newRow("trailing zeros") << bytes(gzip(l) + std::vector<std::uint8_t>(64, 0)) << true;
  QTest::newRow("noise, one member") << bytes(gzip(n)) << false;
  QTest::newRow("noise, two members") << bytes(members(n, {9999})) << false;
}

void TestNrrd::gzipPayloadsLoad() {
  QFETCH(QByteArray, payload);
  QFETCH(bool, compressible);
  const std::vector<std::uint8_t> gz(payload.begin(), payload.end());
  const auto d = only(readNrrd(writeFixture(tmp_, "members.nrrd", kHeader, gz)));
  QVERIFY(d);
  const auto& got = d->image->bytes();
  QVERIFY(std::vector<std::uint8_t>(got.begin(), got.end()) == (compressible ? labels() : noise()));
}

void TestNrrd::damagedGzipGivesErrors_data() {
  QTest::addColumn<QByteArray>("payload");
  QTest::addColumn<QString>("expected");
  const auto l = labels();
  auto row = [](const char* name, const std::vector<std::uint8_t>& gz, const char* expected) {
    QTest::newRow(name) << bytes(gz) << QString(expected);
  };
  auto cut = [](std::vector<std::uint8_t> v, std::size_t n) { v.resize(n); return v; };
  auto flip = [](std::vector<std::uint8_t> v, std::size_t at) { v[at] ^= 0x55; return v; };
  const auto one = gzip(l);
  row("truncated in the stream", cut(one, one.size() / 2), "ends after");
  row("truncated trailer", cut(one, one.size() - 3), "checksum is missing");
  row("CRC-32 mismatch", flip(one, one.size() - 6), "corrupt");
  row("size mismatch in the trailer", flip(one, one.size() - 2), "corrupt");
  row("invalid block type", [&] { auto g = one; g[10] = 0x07; return g; }(), "corrupt");
  row("second member missing", gzip(std::vector<std::uint8_t>(l.begin(), l.begin() + 20000)), "ends after 20000 of the 32768");
  row("second member cut", cut(members(l, {20000}), members(l, {20000}).size() - 8), "checksum is missing");
  row("member beyond the size", one + gzip(std::vector<std::uint8_t>(100, 7)), "decodes to more than the 32768 bytes");
  row("one member too long", gzip(l + std::vector<std::uint8_t>(10, 0)), "decodes to more than the 32768 bytes");
}

void TestNrrd::damagedGzipGivesErrors() {
  QFETCH(QByteArray, payload);
  QFETCH(QString, expected);
  const std::vector<std::uint8_t> gz(payload.begin(), payload.end());
  const std::string path = writeFixture(tmp_, "damaged.nrrd", kHeader, gz);
  const LoadResult r = readNrrd(path);
  QVERIFY(!r.ok());
  QVERIFY2(r.error.rfind(path + ": ", 0) == 0, r.error.c_str());  // names the file
  QVERIFY2(r.error.find(expected.toStdString()) != std::string::npos, r.error.c_str());
}
