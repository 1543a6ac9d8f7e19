// Synthetic fixtures written by the test: encodings, spaces, detached forms, segmentations.
#include <cmath>
#include <cstring>

#include "NrrdTest.h"
#include "io/nrrd/NrrdReader.h"
#include "io/nrrd/SegNrrdStorage.h"

using namespace fivrs;
using namespace nrrdtest;

namespace {

const std::string kMagic = "NRRD0004\n";

std::vector<std::uint8_t> int16Bytes(const std::vector<int16_t>& v, bool bigEndian) {
  std::vector<std::uint8_t> out;
  for (int16_t x : v) {
    const auto u = static_cast<std::uint16_t>(x);
    const std::uint8_t hi = static_cast<std::uint8_t>(u >> 8), lo = static_cast<std::uint8_t>(u & 0xff);
    out.push_back(bigEndian ? hi : lo);
    out.push_back(bigEndian ? lo : hi);
  }
  return out;
}

std::vector<int16_t> ramp(int n) {
  std::vector<int16_t> v;
  for (int i = 0; i < n; ++i) v.push_back(static_cast<int16_t>(i * 1000 - 7000));
  return v;
}

int splitCount(const std::string& s) {
  int n = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s[i] != ' ' && (i == 0 || s[i - 1] == ' ')) ++n;
  return n;
}

std::string segHeader(const std::string& sizes, const std::string& kinds, const std::string& dirs,
                      const std::string& keys) {
  return kMagic + "type: unsigned char\ndimension: " + std::to_string(splitCount(sizes)) +
         "\nspace: left-posterior-superior\nsizes: " + sizes + "\nspace directions: " + dirs + "\nkinds: " + kinds +
         "\nencoding: raw\nspace origin: (0,0,0)\n" + keys + "\n";
}

}  // namespace

void TestNrrd::bigEndianInt16() {
  const auto values = ramp(24);
  const std::string header = kMagic + "type: int16\ndimension: 3\nsizes: 2 3 4\nendian: big\nencoding: raw\n"
                             "space: LPS\nspace directions: (1,0,0) (0,1,0) (0,0,1)\n\n";
  const auto ds = only(readNrrd(writeFixture(tmp_, "big.nrrd", header, int16Bytes(values, true))));
  QVERIFY(ds);
  const int16_t* p = ds->image->data<int16_t>();
  QVERIFY(p);
  for (int i = 0; i < 24; ++i) QCOMPARE(p[i], values[i]);
  // The same through gzip.
  const std::string gzHeader = kMagic + "type: signed short int\ndimension: 3\nsizes: 2 3 4\nendian: big\n"
                               "encoding: gz\nspacings: 1 1 1\n\n";
  const auto gz = only(readNrrd(writeFixture(tmp_, "big_gz.nrrd", gzHeader, gzip(int16Bytes(values, true)))));
  QVERIFY(gz);
  QVERIFY(gz->image->bytes() == ds->image->bytes());
}

void TestNrrd::asciiAndHex() {
  const std::string a = kMagic + "type: float\ndimension: 2\nsizes: 3 2\nencoding: text\nspacings: 0.5 0.25\n\n"
                                 "1.5, -2 3e2\n  4\n5 nan\n";
  auto ds = only(readNrrd(writeFixture(tmp_, "ascii.nrrd", a)));
  QVERIFY(ds);
  QCOMPARE(ds->geometry().dims, (Index3{3, 2, 1}));
  const float* f = ds->image->data<float>();
  QCOMPARE(f[0], 1.5f);
  QCOMPARE(f[1], -2.0f);
  QCOMPARE(f[2], 300.0f);
  QCOMPARE(f[4], 5.0f);
  QVERIFY(std::isnan(f[5]));
  // hex: big-endian ushort 0x0102 0xA0FF, whitespace and case ignored.
  const std::string h = kMagic + "type: ushort\ndimension: 1\nsizes: 2\nendian: big\nencoding: hex\n\n0102 a0\nFf\n";
  ds = only(readNrrd(writeFixture(tmp_, "hex.nrrd", h)));
  QVERIFY(ds);
  QCOMPARE(ds->image->data<std::uint16_t>()[0], std::uint16_t(0x0102));
  QCOMPARE(ds->image->data<std::uint16_t>()[1], std::uint16_t(0xA0FF));
  // A value that does not fit the type is an error, not a silent wrap.
  const std::string bad = kMagic + "type: uchar\ndimension: 1\nsizes: 2\nencoding: ascii\n\n1 300\n";
  const LoadResult r = readNrrd(writeFixture(tmp_, "bad_ascii.nrrd", bad));
  QVERIFY(!r.ok());
  QVERIFY2(r.error.find("'300'") != std::string::npos, r.error.c_str());
}

void TestNrrd::rasAndLasConvertedToLps() {
  const std::vector<std::uint8_t> voxels(8, 7);
  const std::string ras = kMagic + "type: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
                                   "space: right-anterior-superior\n"
                                   "space directions: (0.5,0,0) (0,0.7,0) (0,0,2)\nspace origin: (10,20,30)\n\n";
  auto ds = only(readNrrd(writeFixture(tmp_, "ras.nrrd", ras, voxels)));
  QVERIFY(ds);
  QCOMPARE(ds->geometry().origin, (Vec3{-10, -20, 30}));
  QCOMPARE(ds->geometry().spacing, (Vec3{0.5, 0.7, 2}));
  QCOMPARE(ds->geometry().direction, (std::array<double, 9>{-1, 0, 0, 0, -1, 0, 0, 0, 1}));
  // An RAS point maps to the negated-x/y LPS point.
  const Vec3 p = ds->geometry().indexToPhysical({1, 1, 1});
  QVERIFY(std::fabs(p[0] + 10.5) < 1e-12 && std::fabs(p[1] + 20.7) < 1e-12 && std::fabs(p[2] - 32) < 1e-12);
  QVERIFY(ds->warnings.empty());

  const std::string las = kMagic + "type: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\nspace: LAS\n"
                                   "space directions: (1,0,0) (0,1,0) (0,0,1)\nspace origin: (10,20,30)\n\n";
  ds = only(readNrrd(writeFixture(tmp_, "las.nrrd", las, voxels)));
  QVERIFY(ds);
  QCOMPARE(ds->geometry().origin, (Vec3{10, -20, 30}));
  QCOMPARE(ds->geometry().direction, (std::array<double, 9>{1, 0, 0, 0, -1, 0, 0, 0, 1}));

  // scanner-xyz is read as LPS (as 3D Slicer does); a rotated grid is reported as oblique.
  const double c = std::cos(0.3), s = std::sin(0.3);
  const std::string obl = kMagic + "type: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\nspace: scanner-xyz\n"
                                   "space directions: (" + std::to_string(c) + "," + std::to_string(s) + ",0) (" +
                          std::to_string(-s) + "," + std::to_string(c) + ",0) (0,0,1)\nspace origin: (1,2,3)\n\n";
  ds = only(readNrrd(writeFixture(tmp_, "obl.nrrd", obl, voxels)));
  QVERIFY(ds);
  QCOMPARE(ds->geometry().origin, (Vec3{1, 2, 3}));
  QCOMPARE(ds->warnings.size(), std::size_t(1));
  QCOMPARE(ds->warnings[0].code, std::string("oblique"));
}

void TestNrrd::spacingsOnlyAndNoGeometry() {
  const std::vector<std::uint8_t> voxels(8, 1);
  auto ds = only(readNrrd(writeFixture(
      tmp_, "spacings.nrrd", kMagic + "type: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\nspacings: 0.3 0.4 -2\n\n",
      voxels)));
  QVERIFY(ds);
  QCOMPARE(ds->geometry().spacing, (Vec3{0.3, 0.4, 2}));
  QCOMPARE(ds->geometry().direction, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, -1}));
  QVERIFY(ds->warnings.empty());
  ds = only(readNrrd(writeFixture(tmp_, "nogeo.nrrd", kMagic + "type: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n",
                                  voxels)));
  QVERIFY(ds);
  QCOMPARE(ds->warnings.size(), std::size_t(1));
  QCOMPARE(ds->warnings[0].code, std::string("no-geometry"));
  QCOMPARE(ds->geometry().spacing, (Vec3{1, 1, 1}));
}

void TestNrrd::detachedListAndPrintf() {
  // 4x3x5 int16: five slice files, named two ways, one with a line skip each.
  const auto values = ramp(60);
  for (int k = 0; k < 5; ++k) {
    const std::vector<int16_t> slice(values.begin() + k * 12, values.begin() + (k + 1) * 12);
    char name[32];
    std::snprintf(name, sizeof name, "slice%03d.raw", k * 2 + 1);
    writeFixture(tmp_, name, "", int16Bytes(slice, false));
    writeFixture(tmp_, "part" + std::to_string(k) + ".txt", "skip me\n", int16Bytes(slice, false));
  }
  const std::string common = kMagic + "type: short\ndimension: 3\nsizes: 4 3 5\nendian: little\nencoding: raw\n";
  const auto printf_ = only(readNrrd(writeFixture(tmp_, "printf.nhdr", common + "data file: slice%03d.raw 1 9 2 2\n")));
  QVERIFY(printf_);
  const auto list = only(readNrrd(writeFixture(
      tmp_, "list.nhdr",
      common + "line skip: 1\ndata file: LIST\npart0.txt\npart1.txt\npart2.txt\npart3.txt\npart4.txt\n")));
  QVERIFY(list);
  QCOMPARE(printf_->image->bytes(), int16Bytes(values, false));
  QCOMPARE(list->image->bytes(), int16Bytes(values, false));
  // Descending printf ranges are legal too: 9, 7, ... 1 gives the slices in reverse.
  const auto down = only(readNrrd(writeFixture(tmp_, "down.nhdr", common + "data file: slice%03d.raw 9 1 -2\n")));
  QVERIFY(down);
  QCOMPARE(down->image->valueAt(0, 0, 0), double(values[48]));
  // A file list that does not match the sizes is an error.
  const LoadResult r = readNrrd(writeFixture(tmp_, "short_list.nhdr", common + "data file: LIST\npart0.txt\n"));
  QVERIFY(!r.ok());
  QVERIFY2(r.error.find("names 1 files but the sizes need 5") != std::string::npos, r.error.c_str());
}

void TestNrrd::layeredSegmentationWithOverlap() {
  // 4-D: 2 layers x 4x4x4. "bone" (layer 0, label 1) fills i < 3, "nerve" (layer 1, label 2)
  // fills i >= 2: they overlap where i == 2. "canal" (layer 0, label 3) is one voxel.
  std::vector<std::uint8_t> data;
  for (int v = 0; v < 64; ++v) {
    const int i = v % 4;
    data.push_back(v == 63 ? 3 : (i < 3 ? 1 : 0));
    data.push_back(i >= 2 ? 2 : 0);
  }
  const std::string keys =
      "Segment0_ID:=bone\nSegment0_Name:=bone\nSegment0_Color:=1 1 0.8\nSegment0_LabelValue:=1\nSegment0_Layer:=0\n"
      "Segment1_ID:=nerve\nSegment1_Name:=facial nerve\nSegment1_Color:=1 0 0\nSegment1_LabelValue:=2\nSegment1_Layer:=1\n"
      "Segment1_Tags:=Custom:keep me|\n"
      "Segment2_ID:=canal\nSegment2_Name:=canal\nSegment2_Color:=0 0 1\nSegment2_LabelValue:=3\nSegment2_Layer:=0\n"
      "Segmentation_MasterRepresentation:=Binary labelmap\n";
  const std::string path = writeFixture(
      tmp_, "layers.seg.nrrd", segHeader("2 4 4 4", "list domain domain domain", "none (1,0,0) (0,1,0) (0,0,1)", keys), data);
  const LoadResult r = readNrrd(path);
  QCOMPARE(r.format, std::string("seg.nrrd"));
  const auto ds = only(r);
  QVERIFY(ds);
  QCOMPARE(ds->geometry().dims, (Index3{4, 4, 4}));
  QCOMPARE(ds->segmentation->layerCount(), 2);
  const auto& segs = ds->segmentation->segments();
  QCOMPARE(segs.size(), std::size_t(3));
  QCOMPARE(segs[1].name, std::string("facial nerve"));
  QVERIFY(segs[1].critical);
  QVERIFY(!segs[0].critical);
  const auto counts = ds->segmentation->voxelCounts();
  QCOMPARE(counts[0], std::size_t(48));  // 16 rows x 3
  QCOMPARE(counts[1], std::size_t(32));
  QCOMPARE(counts[2], std::size_t(1));
  // Overlap: voxel (2,0,0) is bone in layer 0 and nerve in layer 1.
  QCOMPARE(ds->segmentation->layer(0).valueAt(2, 0, 0), 1.0);
  QCOMPARE(ds->segmentation->layer(1).valueAt(2, 0, 0), 2.0);
  // image = layer 0.
  QVERIFY(ds->image->bytes() == ds->segmentation->layer(0).bytes());
  QCOMPARE(segNrrdMetadataOf(ds->segmentation.get()).segmentFields.at("nerve").at("Tags"), std::string("Custom:keep me|"));
}

void TestNrrd::emptySegmentation() {
  // What Slicer writes for a segmentation without segments: a 1x1x1 zero image with metadata.
  const std::string path = writeFixture(
      tmp_, "empty.seg.nrrd",
      segHeader("1 1 1", "domain domain domain", "(1,0,0) (0,1,0) (0,0,1)",
                "Segmentation_ContainedRepresentationNames:=Binary labelmap|\n"
                "Segmentation_MasterRepresentation:=Binary labelmap\nSegmentation_ReferenceImageExtentOffset:=0 0 0\n"),
      {0});
  const LoadResult r = readNrrd(path);
  QCOMPARE(r.format, std::string("seg.nrrd"));
  const auto ds = only(r);
  QVERIFY(ds && ds->segmentation);
  QCOMPARE(ds->segmentation->segments().size(), std::size_t(0));
  QVERIFY(!ds->hasSegments());
}

void TestNrrd::headerOver4KB() {
  std::string keys;
  for (int n = 0; n < 200; ++n) keys += "note" + std::to_string(n) + ":=" + std::string(40, 'x') + "\n";
  const std::string header = kMagic + "# " + std::string(3000, 'c') + "\ntype: uchar\ndimension: 3\nsizes: 2 2 2\n"
                                      "encoding: raw\nspacings: 1 1 1\n" + keys + "\n";
  QVERIFY(header.size() > 12000);
  const std::vector<std::uint8_t> voxels{1, 2, 3, 4, 5, 6, 7, 8};
  const auto ds = only(readNrrd(writeFixture(tmp_, "bigheader.nrrd", header, voxels)));
  QVERIFY(ds);
  QVERIFY(ds->image->bytes() == voxels);
}

void TestNrrd::croppedExtent() {
  // A segmentation cropped to a sub-box of its reference image: the file's origin is already
  // shifted (Slicer writes it so) and the offset is recorded. The grid is kept as loaded.
  std::vector<std::uint8_t> data(3 * 2 * 2, 0);
  data[5] = 1;
  const std::string keys = "Segment0_ID:=s\nSegment0_Name:=sigmoid sinus\nSegment0_LabelValue:=1\nSegment0_Layer:=0\n"
                           "Segment0_Extent:=2 2 1 1 0 0\nSegmentation_ReferenceImageExtentOffset:=10 20 5\n";
  std::string header = segHeader("3 2 2", "domain domain domain", "(0.5,0,0) (0,0.5,0) (0,0,1)", keys);
  header.replace(header.find("space origin: (0,0,0)"), 21, "space origin: (5,10,5)");
  const auto ds = only(readNrrd(writeFixture(tmp_, "crop.seg.nrrd", header, data)));
  QVERIFY(ds);
  QCOMPARE(ds->geometry().dims, (Index3{3, 2, 2}));
  QCOMPARE(ds->geometry().origin, (Vec3{5, 10, 5}));
  QCOMPARE(ds->segmentation->voxelCounts()[0], std::size_t(1));
  QVERIFY(ds->segmentation->segments()[0].critical);
  QCOMPARE(segNrrdMetadataOf(ds->segmentation.get()).fields.at("Segmentation_ReferenceImageExtentOffset"),
           std::string("10 20 5"));
}

void TestNrrd::legacySegmentation() {
  // Slicer 4.8's layout: Segmentation_Extent, the segment axis last, no LabelValue/Layer;
  // every list index is one segment whose non-zero voxels are inside.
  std::vector<std::uint8_t> data(2 * 2 * 1 * 2, 0);
  data[0] = 1;
  data[1] = 255;
  data[4 + 3] = 1;
  const std::string keys = "Segment0_ID:=a\nSegment0_Name:=a\nSegment1_ID:=b\nSegment1_Name:=b\n"
                           "Segmentation_Extent:=0 1 0 1 0 0\n";
  const auto ds = only(readNrrd(writeFixture(
      tmp_, "legacy.seg.nrrd", segHeader("2 2 1 2", "domain domain domain list", "(1,0,0) (0,1,0) (0,0,1) none", keys),
      data)));
  QVERIFY(ds);
  QCOMPARE(ds->segmentation->layerCount(), 2);
  const auto& segs = ds->segmentation->segments();
  QCOMPARE(segs.size(), std::size_t(2));
  QCOMPARE(segs[1].layer, 1);
  QCOMPARE(segs[1].labelValue, 1);
  QCOMPARE(ds->segmentation->voxelCounts(), (std::vector<std::size_t>{2, 1}));
}
