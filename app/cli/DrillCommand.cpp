#include "DrillCommand.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "CliFail.h"
#include "core/SegmentationResampler.h"
#include "io/DataSource.h"
#include "io/DatasetWriter.h"
#include "engine/DrillEngine.h"
#include "sim/DrillSimulation.h"
#include "sim/Scenario.h"

const char* const kDrillUsage =
    "  drill PATH --scenario SCENARIO.json --out DIR [--segmentation FILE.seg.nrrd] [--realtime]\n"
    "        [--save-result FILE.seg.nrrd]\n"
    "        [--batch-seconds S] [--participant ID] [--ct-materials TABLE.json] [--uniform-hardness] [--json]\n"
    "                                      run a scripted drilling session headless and record it\n"
    "                                      (a CT without segmentation is drilled from its densities;\n"
    "                                      --segmentation puts one made on the CT PATH onto it, and bone\n"
    "                                      hardness then follows the CT's density unless --uniform-hardness)\n";

namespace {

using fivrs::cli::fail;

struct DrillOptions {
  std::string path, scenario, out, saveResult, participant = "anonymous", ctMaterials, segmentation;
  double batchSeconds = 30.0;
  bool realtime = false, json = false, uniformHardness = false;
};

bool parse(const std::vector<std::string>& args, DrillOptions* o, std::string* error) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string* into) {
      if (i + 1 >= args.size()) { *error = a + " needs a value"; return false; }
      *into = args[++i];
      return true;
    };
    if (a == "--scenario") { if (!value(&o->scenario)) return false; }
    else if (a == "--out") { if (!value(&o->out)) return false; }
    else if (a == "--save-result") { if (!value(&o->saveResult)) return false; }
    else if (a == "--participant") { if (!value(&o->participant)) return false; }
    else if (a == "--ct-materials") { if (!value(&o->ctMaterials)) return false; }
    else if (a == "--segmentation") { if (!value(&o->segmentation)) return false; }
    else if (a == "--batch-seconds") {
      std::string v;
      if (!value(&v)) return false;
      try { o->batchSeconds = std::stod(v); } catch (const std::exception&) { o->batchSeconds = 0; }
      if (!(o->batchSeconds >= 1)) { *error = "--batch-seconds must be a number of seconds >= 1"; return false; }
    }
    else if (a == "--realtime") o->realtime = true;
    else if (a == "--uniform-hardness") o->uniformHardness = true;
    else if (a == "--json") o->json = true;
    else if (!a.empty() && a[0] == '-') { *error = "unknown option '" + a + "' for drill; see fivrs-cli --help"; return false; }
    else if (o->path.empty()) o->path = a;
    else { *error = "drill takes one PATH (got '" + o->path + "' and '" + a + "')"; return false; }
  }
  if (o->path.empty()) { *error = "drill needs the anatomy PATH"; return false; }
  if (o->scenario.empty()) { *error = "drill needs --scenario SCENARIO.json"; return false; }
  if (o->out.empty()) { *error = "drill needs --out DIR (the recording folder)"; return false; }
  return true;
}

}  // namespace

int runDrill(const std::vector<std::string>& args) {
  DrillOptions o;
  std::string error;
  if (!parse(args, &o, &error)) return fail(error);

  const fivrs::sim::Scenario scenario = fivrs::sim::loadScenario(o.scenario);
  const fivrs::LoadResult loaded = fivrs::loadDataSource(o.path);
  if (!loaded.ok()) return fail(loaded.error.empty() ? "no volume could be loaded from '" + o.path + "'" : loaded.error);
  std::shared_ptr<const fivrs::Dataset> anatomy = loaded.datasets.front();
  if (!o.segmentation.empty()) {
    // The scan PATH with the segmentation shown on it, as the workstation's "open segmentation".
    const fivrs::LoadResult seg = fivrs::loadDataSource(o.segmentation);
    if (!seg.ok()) return fail(seg.error.empty() ? "no segmentation could be loaded from '" + o.segmentation + "'" : seg.error);
    auto paired = std::make_shared<fivrs::Dataset>(*anatomy);
    std::string why;
    if (!fivrs::attachSegmentation(*paired, *seg.datasets.front(), &why))
      return fail("'" + o.segmentation + "' cannot be put on '" + o.path + "': " + why);
    for (const fivrs::Warning& w : paired->warnings)
      if (w.code == "resampled") std::cerr << "warning: '" << o.segmentation << "': " << w.message << "\n";
    anatomy = paired;
  }

  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) return fail("cannot create the recording folder '" + o.out + "': " + ec.message());

  std::string why;
  fivrs::sim::CtMaterialTable table = fivrs::sim::CtMaterialTable::defaults();
  if (!o.ctMaterials.empty()) {
    std::ifstream in(o.ctMaterials);
    if (!in) return fail("cannot read the CT material table '" + o.ctMaterials + "'");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!fivrs::sim::CtMaterialTable::fromJson(text, &table, &why)) return fail("'" + o.ctMaterials + "': " + why);
  }
  fivrs::sim::DrillParameters parameters;
  parameters.hardnessFromCt = !o.uniformHardness;
  auto engine = fivrs::engine::DrillEngine::create(anatomy, parameters, &why, &table);
  if (!engine) return fail("'" + o.path + "': " + why);
  if (!engine->knowsCriticalStructures())
    std::cerr << "warning: '" << o.path << "': "
              << (engine->drilledFromCt() ? "no segmentation: drilled from its densities (CT material table); " : "")
              << "no critical structures are known, so no warning can sound\n";
  // The recorder drains its own channel on its own thread; the simulation never waits for disk
  // in real time, and waits for the recorder (not the other way round) when running ahead.
  engine->setBurr(scenario.waypoints.front().burr);
  fivrs::recording::RecorderOptions recorderOptions;
  recorderOptions.folder = o.out;
  recorderOptions.batchSeconds = o.batchSeconds;
  if (!engine->startRecording(recorderOptions, o.participant, &why))
    std::cerr << "error: recording to '" << o.out << "' failed: " << why << "; the session runs on without it\n";

  const fivrs::sim::ScenarioRunSummary summary =
      engine->runScenario(scenario, o.realtime ? fivrs::sim::Pacing::RealTime : fivrs::sim::Pacing::AsFastAsPossible);
  engine->stopRecording();
  const std::vector<std::string> files = engine->recordedFiles();

  if (!o.saveResult.empty()) {
    const auto drilled = engine->drilledAnatomy();
    drilled->occupancy.reset();
    if (!fivrs::writeDataset(*drilled, o.saveResult, &error)) return fail(error);
  }

  nlohmann::ordered_json j;
  nlohmann::ordered_json removed = nlohmann::ordered_json::object();
  const auto& segments = engine->simulation().material().segments();
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const auto& r = summary.removedBySegment[s];
    if (r.voxels == 0 && r.volumeMm3 == 0) continue;
    removed[segments[s].name] = {{"voxels", r.voxels}, {"volume_mm3", r.volumeMm3}};
  }
  j["removed"] = removed;
  j["removed_volume_mm3"] = summary.removedVolumeMm3;
  j["warnings"] = summary.warnings;
  j["max_force_n"] = summary.maxForceN;
  j["hardness_from_ct"] = parameters.hardnessFromCt && !engine->simulation().material().densityScale().empty();
  j["ticks"] = summary.ticks;
  j["files"] = files;
  if (o.json) {
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "ticks: " << summary.ticks << "\nremoved: " << summary.removedVolumeMm3 << " mm^3\n"
              << "warnings: " << summary.warnings << "\nmax force: " << summary.maxForceN << " N\n";
    for (const auto& [name, r] : removed.items())
      std::cout << "  " << name << ": " << r["voxels"] << " voxels, " << r["volume_mm3"] << " mm^3\n";
  }
  if (const std::string e = engine->recordingError(); !e.empty())
    return fail("the recording in '" + o.out + "' is incomplete: " + e);
  return 0;
}
