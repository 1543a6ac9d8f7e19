#include "AutosegCommand.h"

#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

#include "CliFail.h"
#include "autoseg/AutoSegmenter.h"
#include "io/DataSource.h"
#include "io/DatasetWriter.h"

const char* const kAutosegUsage =
    "  autoseg TARGET --atlas PATH [--atlas PATH ...] [--side left|right] --out OUT.seg.nrrd [--json]\n"
    "      segment TARGET (a CT) from labelled cases (seg.nrrd, ADF yaml, demo:temporal-bone): each atlas\n"
    "      is registered (orientation search, rigid, affine, demons) and its labels fused by majority\n"
    "      vote; progress on stderr, with --json a summary {seconds, side, structures} on stdout\n";

using fivrs::cli::fail;
namespace as = fivrs::autoseg;

namespace {

struct AutosegArgs {
  std::string target, out, side;
  std::vector<std::string> atlases;
  bool json = false;
};

bool endsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

int parse(const std::vector<std::string>& args, AutosegArgs* a) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& o = args[i];
    if (o == "--json") {
      a->json = true;
    } else if (o == "--atlas" || o == "--out" || o == "--side") {
      if (i + 1 >= args.size()) return fail(o + " needs a value; see fivrs-cli autoseg --help");
      const std::string& v = args[++i];
      if (o == "--atlas") a->atlases.push_back(v);
      else if (o == "--out") a->out = v;
      else a->side = v;
    } else if (!o.empty() && o[0] == '-') {
      return fail("unknown option '" + o + "' for autoseg; see fivrs-cli autoseg --help");
    } else if (a->target.empty()) {
      a->target = o;
    } else {
      return fail("autoseg takes one TARGET (got '" + a->target + "' and '" + o + "'); give atlases with --atlas");
    }
  }
  if (a->target.empty()) return fail("autoseg needs TARGET, the CT to segment");
  if (a->atlases.empty()) return fail("autoseg needs at least one --atlas PATH (a labelled case: seg.nrrd, ADF yaml, demo:temporal-bone)");
  if (a->out.empty()) return fail("autoseg needs --out OUT.seg.nrrd");
  if (!endsWith(a->out, ".seg.nrrd"))
    return fail("autoseg writes a 3D Slicer segmentation: --out must end in .seg.nrrd (got '" + a->out + "')");
  if (!a->side.empty() && a->side != "left" && a->side != "right")
    return fail("--side is left or right (got '" + a->side + "')");
  return 0;
}

std::shared_ptr<fivrs::Dataset> loadOne(const std::string& path, const std::string& role, std::string* error) {
  const fivrs::LoadResult r = fivrs::loadDataSource(path);
  if (!r.ok()) {
    *error = r.error.empty() ? "no volume could be loaded from " + role + " '" + path + "'" : r.error;
    return nullptr;
  }
  if (r.datasets.size() > 1) {
    *error = role + " '" + path + "' holds " + std::to_string(r.datasets.size()) + " volumes; point autoseg at one series";
    return nullptr;
  }
  return r.datasets.front();
}

std::string fileName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

int runAutoseg(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << "usage: fivrs-cli\n" << kAutosegUsage;
    return 0;
  }
  AutosegArgs a;
  if (const int rc = parse(args, &a)) return rc;
  std::string error;
  const auto target = loadOne(a.target, "target", &error);
  if (!target) return fail(error);
  std::vector<as::Atlas> atlases;
  for (const std::string& path : a.atlases) {
    const auto d = loadOne(path, "atlas", &error);
    if (!d) return fail(error);
    if (!d->hasSegments())
      return fail("atlas '" + path + "' has no segments: an atlas must be a labelled case (seg.nrrd, ADF yaml, demo:temporal-bone)");
    atlases.push_back({fileName(path), d->segmentation});
  }
  as::Options options;
  if (a.side == "left") options.side = as::Side::Left;
  if (a.side == "right") options.side = as::Side::Right;
  options.log = [](const std::string& line) { std::cerr << "autoseg: " << line << std::endl; };
  as::Result result;
  try {
    result = as::segmentWithAtlases(*target->image, atlases, options);
  } catch (const as::AutosegError& e) {
    return fail(e.what());
  }

  fivrs::Dataset out;
  out.name = "autoseg";
  out.image = target->image;
  out.segmentation = std::make_shared<fivrs::Segmentation>(std::move(result.segmentation));
  if (!fivrs::writeDataset(out, a.out, &error)) return fail(error);
  if (a.json) {
    nlohmann::json structures = nlohmann::json::array();
    for (const auto& s : result.structures)
      structures.push_back({{"name", s.name}, {"voxels", s.voxels}, {"confidence", s.confidence}});
    std::cout << nlohmann::json{{"seconds", result.seconds}, {"side", as::sideName(result.side)}, {"structures", structures}}.dump()
              << "\n";
  }
  return 0;
}
