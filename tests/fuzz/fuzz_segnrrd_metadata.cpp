// libFuzzer target (clang only, see CMakeLists.txt): arbitrary bytes as a 3D Slicer .seg.nrrd
// header, through SegNrrdStorage: the SegmentN_* / Segmentation_* key:=value parsing
// (readSegNrrdTable), the table's checks against label layers (finishSegmentTable), the fields a
// writer produces from it (segNrrdFields), and, when the header declares a small array, the whole
// reader and a write -> read round trip, which must give back what was written.
// Bytes that do not start with the NRRD magic become key:=value lines after a fixed 3-D uint8
// preamble, so the fuzzer spends its time on the segment fields, not on rediscovering the magic.
//   build-fuzz/tests/fuzz_segnrrd_metadata -max_len=16384 corpus/
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>

#include "io/nrrd/NrrdHeader.h"
#include "io/nrrd/NrrdLayout.h"
#include "io/nrrd/NrrdReader.h"
#include "io/nrrd/NrrdWriter.h"
#include "io/nrrd/SegNrrdStorage.h"

namespace {

// A broken invariant: says which, then crashes so libFuzzer keeps the input.
[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "fuzz_segnrrd_metadata: %s %s\n", what, detail.c_str());
  __builtin_trap();
}

const std::string kPreamble =
    "NRRD0004\ntype: unsigned char\ndimension: 3\nspace: left-posterior-superior\nsizes: 4 4 4\n"
    "space directions: (1,0,0) (0,1,0) (0,0,1)\nkinds: domain domain domain\nencoding: raw\n"
    "space origin: (0,0,0)\n";

// The two scratch files of this process ("in", "out"), removed when it exits.
struct TempFiles {
  std::string in = "/tmp/fuzz_segnrrd_" + std::to_string(::getpid()) + "_in.seg.nrrd";
  std::string out = "/tmp/fuzz_segnrrd_" + std::to_string(::getpid()) + "_out.seg.nrrd";
  ~TempFiles() {
    std::remove(in.c_str());
    std::remove(out.c_str());
  }
};
const TempFiles& tempFiles() {
  static const TempFiles files;
  return files;
}

// The segment table and writer fields against a small label volume with `layers` layers.
void tableAgainstLayers(const fivrs::NrrdHeaderText& text, const std::uint8_t* data, std::size_t size) {
  fivrs::SegNrrdTable table = fivrs::readSegNrrdTable(text);
  int layers = 1;
  for (const auto& s : table.segments) layers = std::max(layers, std::min(s.layer, 3) + 1);
  fivrs::ImageGeometry g;
  g.dims = {4, 3, 2};
  fivrs::Segmentation seg(g, layers);
  for (int l = 0; l < layers; ++l) {
    auto& b = seg.layer(l).bytes();
    for (std::size_t v = 0; v < b.size(); ++v) b[v] = size ? data[(v + 7 * l) % size] % 5 : 0;
  }
  fivrs::finishSegmentTable(seg, table);
  for (const auto& s : seg.segments())
    if (s.layer < 0 || s.layer >= seg.layerCount() || s.labelValue < 1 || s.labelValue > 255)
      fail("finishSegmentTable kept an impossible segment", s.name);
  const auto fields = fivrs::segNrrdFields(seg, table.metadata);
  if (!seg.segments().empty() && !fields.count("Segment0_ID")) fail("segNrrdFields lost Segment0_ID");
}

// Reads the bytes as a file; a segmentation that loads must survive being written and read back.
void readAndRoundTrip(const std::string& bytes) {
  const std::string& in = tempFiles().in;
  std::FILE* f = std::fopen(in.c_str(), "wb");
  if (!f) return;
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
  const fivrs::LoadResult r = fivrs::readNrrd(in);
  if (!r.ok()) {
    if (r.error.rfind(in, 0) != 0) fail("an error does not name the file:", r.error);
    return;
  }
  const fivrs::Dataset& d = *r.datasets.front();
  if (r.format != "seg.nrrd" || !d.segmentation) return;
  const fivrs::Segmentation& a = *d.segmentation;
  if (d.image->geometry().dims != a.geometry().dims) fail("image and segmentation grids differ");
  const std::string& out = tempFiles().out;
  std::string error;
  if (!fivrs::writeSegNrrd(d, out, &error)) return;
  const fivrs::LoadResult back = fivrs::readNrrd(out);
  if (!back.ok() || !back.datasets.front()->segmentation) fail("the written file does not read back:", back.error);
  const fivrs::Segmentation& b = *back.datasets.front()->segmentation;
  if (b.layerCount() != a.layerCount() || b.segments().size() != a.segments().size())
    fail("layers or segments changed in the round trip:",
         std::to_string(a.layerCount()) + " layers, " + std::to_string(a.segments().size()) + " segments -> " +
             std::to_string(b.layerCount()) + ", " + std::to_string(b.segments().size()));
  for (int l = 0; l < a.layerCount(); ++l)
    if (a.layer(l).bytes() != b.layer(l).bytes()) fail("labels changed in the round trip");
  for (std::size_t s = 0; s < a.segments().size(); ++s) {
    const auto &x = a.segments()[s], &y = b.segments()[s];
    if (x.name != y.name || x.labelValue != y.labelValue || x.layer != y.layer)
      fail("a segment changed in the round trip:", "'" + x.name + "' -> '" + y.name + "' label " +
           std::to_string(x.labelValue) + " -> " + std::to_string(y.labelValue) + " layer " +
           std::to_string(x.layer) + " -> " + std::to_string(y.layer));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (bytes.rfind("NRRD000", 0) != 0) {
    bytes = kPreamble + bytes + "\n\n";
    for (int v = 0; v < 64; ++v) bytes.push_back(static_cast<char>(v % 3));  // the 4x4x4 labels
  }
  fivrs::NrrdHeaderText text;
  std::string why;
  if (!fivrs::parseNrrdHeaderText(bytes.data(), bytes.size(), true, &text, &why)) return 0;
  fivrs::isSegNrrdHeader(text);
  tableAgainstLayers(text, data, size);
  fivrs::NrrdInfo info;
  fivrs::NrrdLayout layout;
  if (!fivrs::interpretNrrdHeader(text, &info, &why) || !fivrs::computeNrrdLayout(info, &layout, &why)) return 0;
  // Small arrays only: the reader refuses only what exceeds available memory.
  double total = static_cast<double>(info.elementSize());
  for (std::uint64_t s : info.sizes) total *= static_cast<double>(s);
  if (total > 1 << 20 || layout.geometry.voxelCount() * std::max<std::uint64_t>(layout.listSize, 1) > (1u << 20)) return 0;
  readAndRoundTrip(bytes);
  return 0;
}
