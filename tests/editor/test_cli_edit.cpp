// fivrs-cli edit end to end, as a process: a real CT (shared/data/slicer-segmentation/CTChest4.nrrd,
// HU) thresholded for bone, saved, read back through loadDataSource and compared with a count
// made here from the CT itself; the same on top of 3D Slicer's own segmentation of that CT; and
// the refusals (one "error:" line, exit code 2, naming what is wrong).
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/Dataset.h"
#include "editor/SegmentEditor.h"
#include "editor/ThresholdEffect.h"
#include "io/DataSource.h"
#include "io/DatasetWriter.h"

using namespace fivrs;

namespace {

const std::string kData = std::string(FIVRS_SHARED_DATA_DIR) + "/slicer-segmentation/";
const std::string kCt = kData + "CTChest4.nrrd";
const std::string kSlicerSeg = kData + "Segmentation.seg.nrrd";

struct Run {
  int code = -1;
  std::string out, err;
};

Run cli(const QStringList& args) {
  QProcess p;
  p.start(FIVRS_CLI_BIN, args);
  Run r;
  if (!p.waitForFinished(120000)) return r;
  r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = p.readAllStandardOutput().toStdString();
  r.err = p.readAllStandardError().toStdString();
  return r;
}

QStringList args(std::initializer_list<std::string> list) {
  QStringList out;
  for (const auto& s : list) out << QString::fromStdString(s);
  return out;
}

// The header lines of a NRRD file (up to the blank line before the data).
std::vector<std::string> headerLines(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(f, line) && !line.empty()) lines.push_back(line);
  return lines;
}

bool hasLine(const std::vector<std::string>& lines, const std::string& line) {
  return std::find(lines.begin(), lines.end(), line) != lines.end();
}

std::shared_ptr<Dataset> load(const std::string& path) {
  const LoadResult r = loadDataSource(path);
  return r.ok() && r.datasets.size() == 1 ? r.datasets.front() : nullptr;
}

// The colour the editor gives the n-th segment it adds to an empty table (what the CLI's new
// segment gets when it is the n-th).
Color paletteColour(int n) {
  ImageGeometry g;
  g.dims = {2, 2, 2};
  editor::SegmentEditor e(std::make_shared<Segmentation>(g, 1), nullptr);
  int index = 0;
  for (int i = 0; i <= n; ++i) index = e.addSegment();
  return e.segmentation().segments()[index].color;
}

}  // namespace

class TestCliEdit : public QObject {
  Q_OBJECT
 private slots:
  void thresholdBoneOnRealCt();
  void editOnTopOfSlicersSegmentation();
  void refusals();

 private:
  QTemporaryDir tmp_;
};

// The voxels of the CT in [lo, hi], counted here from the loaded image.
static std::vector<bool> thresholdHere(const Volume& ct, double lo, double hi) {
  std::vector<bool> in(ct.voxelCount());
  for (std::size_t n = 0; n < in.size(); ++n) in[n] = ct.valueAt(n) >= lo && ct.valueAt(n) <= hi;
  return in;
}

void TestCliEdit::thresholdBoneOnRealCt() {
  QVERIFY(tmp_.isValid());
  const auto ct = load(kCt);
  QVERIFY(ct);
  const editor::ThresholdPreset* bone = editor::findThresholdPreset("bone");
  QVERIFY(bone);
  const std::string lo = std::to_string(int(bone->low)), hi = std::to_string(int(bone->high));
  const std::string out = tmp_.filePath("bone.seg.nrrd").toStdString();
  const Run r = cli(args({"edit", kCt, "--op", "threshold:" + lo + ":" + hi, "--segment", "Bone", "--out", out}));
  QVERIFY2(r.code == 0, r.err.c_str());
  QVERIFY(r.err.empty());

  const LoadResult back = loadDataSource(out);
  QVERIFY2(back.ok(), back.error.c_str());
  QCOMPARE(back.format, std::string("seg.nrrd"));
  const auto ds = back.datasets.front();
  QVERIFY(ds->segmentation);
  const Segmentation& seg = *ds->segmentation;
  QVERIFY(seg.geometry().sameGrid(ct->geometry()));
  QCOMPARE(seg.segments().size(), std::size_t(1));
  const Segment& s = seg.segments()[0];
  QCOMPARE(s.name, std::string("Bone"));
  QCOMPARE(s.id, std::string("Segment_1"));
  QCOMPARE(s.labelValue, 1);
  QCOMPARE(s.layer, 0);
  const Color want = paletteColour(0);
  QVERIFY(std::fabs(s.color.r - want.r) < 1e-5 && std::fabs(s.color.g - want.g) < 1e-5 && std::fabs(s.color.b - want.b) < 1e-5);

  // Exactly the CT's voxels in the HU range: the chest's ribs and spine, thousands of voxels.
  const auto expected = thresholdHere(*ct->image, bone->low, bone->high);
  std::size_t count = 0;
  VoxelBox box;
  const ImageGeometry& g = ct->geometry();
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const std::size_t n = g.linearIndex(i, j, k);
        QCOMPARE(seg.layer(0).bytes()[n] == 1, bool(expected[n]));
        if (expected[n]) {
          ++count;
          box.merge({{i, j, k}, {i, j, k}});
        }
      }
  QVERIFY2(count > 5000 && count < g.voxelCount() / 4, qPrintable(QString::number(count)));
  QCOMPARE(seg.voxelCounts()[0], count);

  // The header is Slicer's: its fixed fields as Slicer wrote them for this very grid, the
  // segment's fields and the segmentation's.
  const auto lines = headerLines(out);
  const auto slicers = headerLines(kSlicerSeg);
  QCOMPARE(lines.at(0), std::string("NRRD0004"));
  for (const char* field : {"type: ", "dimension: ", "space: ", "sizes: ", "space directions: ", "kinds: ", "encoding: ", "space origin: "}) {
    auto find = [&](const std::vector<std::string>& ls) {
      for (const auto& l : ls)
        if (l.rfind(field, 0) == 0) return l;
      return std::string();
    };
    QVERIFY2(!find(lines).empty(), field);
    QCOMPARE(find(lines), find(slicers));
  }
  QVERIFY(hasLine(lines, "Segment0_Name:=Bone"));
  QVERIFY(hasLine(lines, "Segment0_ID:=Segment_1"));
  QVERIFY(hasLine(lines, "Segment0_LabelValue:=1"));
  QVERIFY(hasLine(lines, "Segment0_Layer:=0"));
  QVERIFY(hasLine(lines, "Segment0_Extent:=" + std::to_string(box.lo[0]) + " " + std::to_string(box.hi[0]) + " " +
                             std::to_string(box.lo[1]) + " " + std::to_string(box.hi[1]) + " " +
                             std::to_string(box.lo[2]) + " " + std::to_string(box.hi[2])));
  QVERIFY(std::any_of(lines.begin(), lines.end(), [](const std::string& l) { return l.rfind("Segment0_Color:=", 0) == 0; }));
  QVERIFY(hasLine(lines, "Segmentation_MasterRepresentation:=Binary labelmap"));
  QVERIFY(hasLine(lines, "Segmentation_ContainedRepresentationNames:=Binary labelmap|"));
  QVERIFY(hasLine(lines, "Segmentation_ReferenceImageExtentOffset:=0 0 0"));

  // Effects run in order: keeping the largest island of the bone leaves a part of it.
  const std::string out2 = tmp_.filePath("largest.seg.nrrd").toStdString();
  const Run r2 = cli(args({"edit", kCt, "--op", "threshold:" + lo + ":" + hi, "--op", "islands:keep-largest", "--op",
                           "smooth:closing:7", "--out", out2}));
  QVERIFY2(r2.code == 0, r2.err.c_str());
  const auto largest = load(out2);
  QVERIFY(largest && largest->segmentation);
  QCOMPARE(largest->segmentation->segments().at(0).name, std::string("Segment_1"));  // the default: a new one
  const std::size_t kept = largest->segmentation->voxelCounts()[0];
  QVERIFY2(kept > 0 && kept < count, qPrintable(QString("%1 of %2").arg(kept).arg(count)));
}

void TestCliEdit::editOnTopOfSlicersSegmentation() {
  const auto slicer = load(kSlicerSeg);
  QVERIFY(slicer && slicer->segmentation);
  const Segmentation& before = *slicer->segmentation;
  QCOMPARE(before.segments().size(), std::size_t(7));
  auto indexOf = [](const Segmentation& s, const std::string& name) {
    for (std::size_t i = 0; i < s.segments().size(); ++i)
      if (s.segments()[i].name == name) return int(i);
    return -1;
  };
  const int right = indexOf(before, "right lung"), left = indexOf(before, "left lung");
  QVERIFY(right >= 0 && left >= 0);
  const auto countsBefore = before.voxelCounts();
  QVERIFY(countsBefore[right] > 0 && countsBefore[left] > 0);

  // A new segment made of both lungs: it takes their voxels (Slicer's "overwrite all").
  const std::string out = tmp_.filePath("lungs.seg.nrrd").toStdString();
  const Run r = cli(args({"edit", kCt, "--segmentation", kSlicerSeg, "--op", "logical:add:right lung", "--op",
                          "logical:add:left lung", "--segment", "lungs", "--out", out}));
  QVERIFY2(r.code == 0, r.err.c_str());
  const auto after = load(out);
  QVERIFY(after && after->segmentation);
  const Segmentation& s = *after->segmentation;
  QCOMPARE(s.segments().size(), std::size_t(8));
  const int lungs = indexOf(s, "lungs");
  QCOMPARE(lungs, 7);
  QCOMPARE(s.segments()[7].id, std::string("Segment_8"));
  QCOMPARE(s.segments()[7].labelValue, 8);
  const auto counts = s.voxelCounts();
  QCOMPARE(counts[7], countsBefore[right] + countsBefore[left]);
  QCOMPARE(counts[right], std::size_t(0));
  QCOMPARE(counts[left], std::size_t(0));
  for (int i = 0; i < 7; ++i) {
    QCOMPARE(s.segments()[i].name, before.segments()[i].name);
    QVERIFY(s.segments()[i].color == before.segments()[i].color);
    if (i != right && i != left) QCOMPARE(counts[i], countsBefore[i]);
  }
  // Slicer's terminology tags of the segments it made survive the edit.
  const auto lines = headerLines(out);
  for (const auto& l : headerLines(kSlicerSeg))
    if (l.rfind("Segment0_Tags:=", 0) == 0) QVERIFY(hasLine(lines, l));
  QVERIFY(hasLine(lines, "Segment7_Name:=lungs"));

  // --segment naming an existing segment edits that one.
  const std::string out2 = tmp_.filePath("ribs.seg.nrrd").toStdString();
  const Run r2 = cli(args({"edit", kCt, "--segmentation", kSlicerSeg, "--op", "margin:-3.1", "--segment", "ribs", "--out", out2}));
  QVERIFY2(r2.code == 0, r2.err.c_str());
  const auto ribs = load(out2);
  QVERIFY(ribs && ribs->segmentation);
  QCOMPARE(ribs->segmentation->segments().size(), std::size_t(7));
  const int ribIndex = indexOf(*ribs->segmentation, "ribs");
  const auto ribCounts = ribs->segmentation->voxelCounts();
  QVERIFY(ribCounts[ribIndex] < countsBefore[ribIndex]);

  // Every other spelling runs end to end; removing islands under 1e6 mm3 leaves no rib.
  const Run r3 = cli(args({"edit", kCt, "--segmentation", kSlicerSeg, "--segment", "ribs", "--op", "fill-between-slices",
                           "--op", "smooth:median:7", "--op", "smooth:opening:3", "--op", "logical:intersect:ribs",
                           "--op", "islands:min-mm3:1000000", "--out", out2}));
  QVERIFY2(r3.code == 0, r3.err.c_str());
  QVERIFY2(r3.err.find("warning: segment 'ribs' is empty") != std::string::npos, r3.err.c_str());
  const auto none = load(out2);
  QVERIFY(none && none->segmentation);
  QCOMPARE(none->segmentation->voxelCounts()[ribIndex], std::size_t(0));
  const Run help = cli(args({"edit", "--help"}));
  QCOMPARE(help.code, 0);
  QVERIFY(help.out.find("fill-between-slices") != std::string::npos);
}

void TestCliEdit::refusals() {
  const std::string out = tmp_.filePath("never.seg.nrrd").toStdString();
  // A segmentation on another grid.
  const std::string small = tmp_.filePath("small.seg.nrrd").toStdString();
  {
    Dataset d;
    ImageGeometry g;
    g.dims = {4, 4, 4};
    d.segmentation = std::make_shared<Segmentation>(g, 1);
    d.segmentation->segments().push_back({"Segment_1", "x", 1, 0, {1, 0, 0}});
    d.image = d.segmentation->layerPtr(0);
    std::string error;
    QVERIFY2(writeDataset(d, small, &error), error.c_str());
  }
  const struct {
    std::vector<std::string> args;
    std::vector<std::string> mentions;
  } cases[] = {
      {{"edit", kCt, "--op", "blur:3", "--out", out}, {"blur:3", "unknown effect", "threshold:LO:HI"}},
      {{"edit", kCt, "--op", "margin:abc", "--out", out}, {"margin:abc", "distance in mm"}},
      {{"edit", kCt, "--op", "threshold:300:200", "--out", out}, {"threshold:300:200", "above the high bound"}},
      {{"edit", kCt, "--segmentation", kSlicerSeg, "--op", "logical:add:kidney", "--out", out}, {"'kidney'", "'ribs'", "--segmentation"}},
      {{"edit", kCt, "--op", "logical:subtract:bone", "--out", out}, {"'bone'", "segments: none"}},
      {{"edit", kCt, "--segmentation", small, "--op", "margin:1", "--out", out}, {"not on the grid", "4x4x4", "128x128x34"}},
      {{"edit", kCt, "--op", "margin:1"}, {"--out"}},
      {{"edit", kCt, "--op", "margin:1", "--out", tmp_.filePath("x.nrrd").toStdString()}, {".seg.nrrd", "x.nrrd"}},
      {{"edit", kCt, "--out", out}, {"--op"}},
      {{"edit", "--op", "margin:1", "--out", out}, {"IN"}},
      {{"edit", kData + "missing.nrrd", "--op", "margin:1", "--out", out}, {"missing.nrrd"}},
      {{"edit", kCt, "--op", "margin:1", "--frobnicate", "--out", out}, {"--frobnicate"}},
  };
  for (const auto& c : cases) {
    QStringList a;
    for (const auto& s : c.args) a << QString::fromStdString(s);
    const Run r = cli(a);
    QVERIFY2(r.code == 2, qPrintable(a.join(' ') + " -> " + QString::number(r.code)));
    QVERIFY2(r.err.rfind("error: ", 0) == 0 && std::count(r.err.begin(), r.err.end(), '\n') == 1, r.err.c_str());
    for (const auto& m : c.mentions) QVERIFY2(r.err.find(m) != std::string::npos, (m + " not in: " + r.err).c_str());
    QVERIFY(!QFile::exists(QString::fromStdString(out)));
  }
}

QTEST_GUILESS_MAIN(TestCliEdit)
#include "test_cli_edit.moc"
