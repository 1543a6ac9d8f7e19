// Tissue materials in .seg.nrrd: SegmentN_FivrsMaterial / FivrsHardness / FivrsCritical are
// written for every segment and read back; what a file says wins over the defaults of the name;
// a value that cannot be read is reported and the default kept.
#include <algorithm>
#include <fstream>

#include "NrrdTest.h"
#include "io/nrrd/NrrdReader.h"
#include "io/nrrd/NrrdWriter.h"
#include "io/nrrd/SegNrrdStorage.h"

using namespace fivrs;
using namespace nrrdtest;

namespace {
const Segment* named(const Dataset& d, const std::string& name) {
  for (const Segment& s : d.segmentation->segments())
    if (s.name == name) return &s;
  return nullptr;
}

// The file with one header line replaced (the payload after the blank line is kept as it is).
void replaceHeaderLine(const std::string& path, const std::string& from, const std::string& to) {
  auto bytes = readBytes(path);
  std::string text(bytes.begin(), bytes.end());
  const std::size_t end = text.find("\n\n");
  const std::size_t at = text.find("\n" + from + "\n");
  QVERIFY2(at != std::string::npos && at < end, from.c_str());
  text.replace(at + 1, from.size(), to);
  std::ofstream(path, std::ios::binary) << text;
}
}  // namespace

void TestNrrd::segmentMaterialsRoundTrip() {
  // Slicer's own file has no material fields: the names decide.
  const auto slicer = only(readNrrd(dataDir() + "/slicer-segmentation/Segmentation.seg.nrrd"));
  QVERIFY(slicer);
  QVERIFY(named(*slicer, "ribs")->material == TissueMaterial::Bone);
  QVERIFY(named(*slicer, "right lung")->material == TissueMaterial::Air);
  QVERIFY(named(*slicer, "tissue")->material == TissueMaterial::SoftTissue);
  QCOMPARE(named(*slicer, "tissue")->hardness, defaultHardness(TissueMaterial::SoftTissue));

  Dataset edited = *slicer;
  edited.segmentation = std::make_shared<Segmentation>(*slicer->segmentation);
  Segment& ribs = edited.segmentation->segments()[0];
  QCOMPARE(ribs.name, std::string("ribs"));
  setTissueMaterial(ribs, TissueMaterial::Nerve);
  ribs.hardness = 0.5;
  for (Segment& s : edited.segmentation->segments())
    if (s.name == "right lung") s.critical = true;
  const std::string path = tmp_.filePath("materials.seg.nrrd").toStdString();
  std::string error;
  QVERIFY2(writeSegNrrd(edited, path, &error), error.c_str());
  const auto bytes = readBytes(path);
  const std::string header(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(bytes.size(), 20000)));
  QVERIFY(header.find("\nSegment0_FivrsMaterial:=nerve\n") != std::string::npos);
  QVERIFY(header.find("\nSegment0_FivrsHardness:=0.5\n") != std::string::npos);
  QVERIFY(header.find("\nSegment0_FivrsCritical:=1\n") != std::string::npos);

  const auto back = only(readNrrd(path));
  QVERIFY(back);
  const Segment* r = named(*back, "ribs");
  QVERIFY(r->material == TissueMaterial::Nerve && r->critical);  // the file wins over the name
  QCOMPARE(r->hardness, 0.5);
  QVERIFY(named(*back, "right lung")->critical);
  QVERIFY(named(*back, "right lung")->material == TissueMaterial::Air);
  // Read into the Segment, not kept twice as unknown fields.
  for (const auto& [id, fields] : segNrrdMetadataOf(back->segmentation.get()).segmentFields)
    QVERIFY(!fields.count("FivrsMaterial") && !fields.count("FivrsHardness") && !fields.count("FivrsCritical"));

  // Unreadable values: a warning naming the segment and the value; the name's default is kept.
  replaceHeaderLine(path, "Segment0_FivrsMaterial:=nerve", "Segment0_FivrsMaterial:=granite");
  replaceHeaderLine(path, "Segment0_FivrsCritical:=1", "Segment0_FivrsCritical:=maybe");
  const auto bad = only(readNrrd(path));
  QVERIFY(bad);
  QVERIFY(named(*bad, "ribs")->material == TissueMaterial::Bone);
  QVERIFY(!named(*bad, "ribs")->critical);
  QCOMPARE(named(*bad, "ribs")->hardness, 0.5);  // still explicit and readable
  int warned = 0;
  for (const Warning& w : bad->warnings)
    warned += w.code == "invalid-segment" && w.message.find("'ribs'") != std::string::npos &&
              (w.message.find("granite") != std::string::npos || w.message.find("maybe") != std::string::npos);
  QCOMPARE(warned, 2);
}
