#include "EditCommand.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "CliFail.h"
#include "editor/EffectSpec.h"
#include "editor/SegmentEditor.h"
#include "io/DataSource.h"
#include "io/DatasetWriter.h"

const char* const kEditUsage =
    "  edit IN --op OP [--op OP ...] --out OUT.seg.nrrd [--segment NAME] [--segmentation S.seg.nrrd]\n"
    "      the segment editor's effects, in order, on segment NAME (created if absent; default: a new\n"
    "      one), on IN's segmentation or S (on IN's grid) or a new one; other segments lose the voxels\n"
    "      it takes (3D Slicer's \"overwrite all\"). OP:\n"
    "        threshold:LO:HI                   IN's voxels in [LO, HI] (HU for CT; bone 226:3071)\n"
    "        islands:keep-largest              the largest face-connected island\n"
    "        islands:min-mm3:V                 islands of V mm3 or more\n"
    "        margin:MM                         grow by MM mm (negative shrinks)\n"
    "        smooth:median|opening|closing:MM  kernel of MM mm\n"
    "        logical:add|subtract|intersect:OTHER   with segment OTHER (a name or an id)\n"
    "        fill-between-slices               fill the empty slices between drawn ones\n";

using fivrs::cli::fail;
namespace ed = fivrs::editor;

namespace {

struct EditArgs {
  std::string in, out, segment, segmentation;
  std::vector<std::string> ops;
};

bool endsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// "128x128x34 voxels of 3.05x3.05x10 mm" for grid mismatch messages.
std::string describeGrid(const fivrs::ImageGeometry& g) {
  char text[160];
  std::snprintf(text, sizeof text, "%dx%dx%d voxels of %.4gx%.4gx%.4g mm at (%.4g, %.4g, %.4g)", g.dims[0], g.dims[1],
                g.dims[2], g.spacing[0], g.spacing[1], g.spacing[2], g.origin[0], g.origin[1], g.origin[2]);
  return text;
}

// Exactly one data set from PATH, else *error.
std::shared_ptr<fivrs::Dataset> loadOne(const std::string& path, std::string* error) {
  const fivrs::LoadResult r = fivrs::loadDataSource(path);
  if (!r.ok()) {
    *error = r.error.empty() ? "no volume could be loaded from '" + path + "'" : r.error;
    return nullptr;
  }
  if (r.datasets.size() > 1) {
    *error = "'" + path + "' holds " + std::to_string(r.datasets.size()) +
             " volumes; point edit at one series (a folder or file of its own)";
    return nullptr;
  }
  return r.datasets.front();
}

int parse(const std::vector<std::string>& args, EditArgs* a) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& o = args[i];
    if (o == "--op" || o == "--out" || o == "--segment" || o == "--segmentation") {
      if (i + 1 >= args.size()) return fail(o + " needs a value; see fivrs-cli --help");
      const std::string& v = args[++i];
      if (o == "--op") a->ops.push_back(v);
      else if (o == "--out") a->out = v;
      else if (o == "--segment") a->segment = v;
      else a->segmentation = v;
    } else if (!o.empty() && o[0] == '-') {
      return fail("unknown option '" + o + "' for edit; see fivrs-cli --help");
    } else if (a->in.empty()) {
      a->in = o;
    } else {
      return fail("edit takes one IN (got '" + a->in + "' and '" + o + "'); give a segmentation with --segmentation");
    }
  }
  if (a->in.empty()) return fail("edit needs IN, the image to segment");
  if (a->ops.empty()) return fail(std::string("edit needs at least one --op: ") + ed::effectSpecHelp());
  if (a->out.empty()) return fail("edit needs --out OUT.seg.nrrd");
  if (!endsWith(a->out, ".seg.nrrd"))
    return fail("edit writes a 3D Slicer segmentation: --out must end in .seg.nrrd (got '" + a->out + "')");
  return 0;
}

// The segment names of a segmentation, for "no segment named X" messages.
std::string segmentNames(const fivrs::Segmentation& s) {
  std::string names;
  for (const auto& seg : s.segments()) names += (names.empty() ? "'" : ", '") + seg.name + "'";
  return names.empty() ? "none" : names;
}

}  // namespace

int runEdit(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << "usage: fivrs-cli\n" << kEditUsage;
    return 0;
  }
  EditArgs a;
  if (const int rc = parse(args, &a)) return rc;
  // Every --op is checked before anything is loaded or computed.
  std::vector<std::shared_ptr<const ed::Effect>> effects;
  for (const std::string& op : a.ops) {
    std::string error;
    auto effect = ed::parseEffectSpec(op, &error);
    if (!effect) return fail(error);
    effects.push_back(std::move(effect));
  }

  std::string error;
  const auto input = loadOne(a.in, &error);
  if (!input) return fail(error);
  std::shared_ptr<fivrs::Segmentation> segmentation = input->segmentation;
  std::string segSource = a.in;
  if (!a.segmentation.empty()) {
    const auto seg = loadOne(a.segmentation, &error);
    if (!seg) return fail(error);
    if (!seg->segmentation)
      return fail("'" + a.segmentation + "' is not a segmentation; give a .seg.nrrd (or another labelled file) to --segmentation");
    if (!seg->segmentation->geometry().sameGrid(input->geometry()))
      return fail("the segmentation '" + a.segmentation + "' (" + describeGrid(seg->segmentation->geometry()) +
                  ") is not on the grid of '" + a.in + "' (" + describeGrid(input->geometry()) +
                  "); give the image it was drawn on, or resample it onto this image first (3D Slicer: Segmentations, "
                  "Specify geometry)");
    segmentation = seg->segmentation;
    segSource = a.segmentation;
  }
  if (!segmentation) segmentation = std::make_shared<fivrs::Segmentation>(input->geometry(), 1);
  // A seg.nrrd's image IS its layer 0: threshold a copy, so later --ops read the image as loaded.
  std::shared_ptr<const fivrs::Volume> image = input->image;
  for (int l = 0; l < segmentation->layerCount(); ++l)
    if (segmentation->layerPtr(l) == input->image) image = std::make_shared<const fivrs::Volume>(*input->image);

  ed::SegmentEditor editor(segmentation, image);
  for (std::size_t i = 0; i < effects.size(); ++i) {
    const std::string other = effects[i]->otherSegmentName();
    if (!other.empty() && editor.findSegment(other) < 0)
      return fail("--op '" + a.ops[i] + "': there is no segment named '" + other + "' in '" + segSource +
                  "' (segments: " + segmentNames(*segmentation) + "); name one of them, or pass its segmentation with --segmentation");
  }
  int index = a.segment.empty() ? -1 : editor.findSegment(a.segment);
  if (index < 0) index = editor.addSegment(a.segment);
  for (std::size_t i = 0; i < effects.size(); ++i) {
    try {
      editor.apply(index, effects[i]);
    } catch (const std::invalid_argument& e) {
      return fail("--op '" + a.ops[i] + "' failed: " + e.what());
    }
  }
  const fivrs::Segment& edited = segmentation->segments()[static_cast<std::size_t>(index)];
  if (segmentation->voxelCounts()[static_cast<std::size_t>(index)] == 0)
    std::cerr << "warning: segment '" << edited.name << "' is empty after the edits\n";

  fivrs::Dataset out;
  out.name = edited.name;
  out.image = input->image;
  out.segmentation = segmentation;
  if (!fivrs::writeDataset(out, a.out, &error)) return fail(error);
  return 0;
}
