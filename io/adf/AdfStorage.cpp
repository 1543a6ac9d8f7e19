#include "AdfStorage.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <yaml-cpp/yaml.h>

#include "ColorTable.h"
#include "PngRgba.h"
#include "StackColors.h"
#include "io/common/MemoryGuard.h"

namespace fs = std::filesystem;

namespace fivrs {

namespace {

using Rgba = std::array<uint8_t, 4>;

using AdfVolume = AdfVolumeInfo;

// The first VOLUME block named in `volumes:`; throws with a message naming the missing key.
AdfVolume parseAdf(const YAML::Node& root, const fs::path& baseDir) {
  const YAML::Node volumes = root["volumes"];
  if (!volumes || !volumes.IsSequence() || volumes.size() == 0)
    throw std::runtime_error("no 'volumes:' list; an ADF volume file names its volumes there");
  const std::string key = volumes[0].as<std::string>();
  const YAML::Node v = root[key];
  if (!v) throw std::runtime_error("'volumes:' names '" + key + "' but there is no such block");
  AdfVolume a;
  a.name = v["name"] ? v["name"].as<std::string>() : key;
  const YAML::Node images = v["images"];
  if (!images) throw std::runtime_error("volume '" + key + "' has no 'images:' block (only PNG/JPG stacks are supported)");
  for (const char* k : {"path", "prefix", "format", "count"})
    if (!images[k]) throw std::runtime_error(std::string("volume '") + key + "' images lack '" + k + "'");
  a.imageDir = (baseDir / images["path"].as<std::string>()).string();
  a.prefix = images["prefix"].as<std::string>();
  a.format = images["format"].as<std::string>();
  a.count = images["count"].as<int>();
  const YAML::Node d = v["dimensions"];
  if (!d || !d["x"] || !d["y"] || !d["z"]) throw std::runtime_error("volume '" + key + "' has no 'dimensions: {x, y, z}' (metres)");
  a.dimensionsM = {d["x"].as<double>(), d["y"].as<double>(), d["z"].as<double>()};
  for (double m : a.dimensionsM)
    if (!(m > 0) || m > 10) throw std::runtime_error("volume '" + key + "' dimensions must be positive metres (got " + std::to_string(m) + ")");
  return a;
}

fs::path slicePath(const AdfVolume& a, int index) {
  return fs::path(a.imageDir) / (a.prefix + std::to_string(index) + "." + a.format);
}

std::optional<ColorTable> findColorTable(const fs::path& yamlDir, std::vector<Warning>* warnings, std::string* name) {
  for (const fs::path& dir : {yamlDir, yamlDir.parent_path()}) {
    const fs::path p = dir / "labels.json";
    std::error_code ec;
    if (!fs::exists(p, ec)) continue;
    std::string error;
    auto table = ColorTable::read(p.string(), &error);
    if (table) {
      *name = p.string();
      return table;
    }
    warnings->push_back({"color-table", "colour table ignored: " + error});
  }
  return std::nullopt;
}

}  // namespace

bool parseAdfText(const std::string& yaml, const std::string& baseDir, AdfVolumeInfo* out, std::string* error) {
  try {
    *out = parseAdf(YAML::Load(yaml), fs::path(baseDir));
    return true;
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
}

bool isAdfYaml(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".yaml" || ext == ".yml" || ext == ".adf";
}

LoadResult readAdf(const std::string& yamlPath) {
  LoadResult r;
  r.path = yamlPath;
  r.format = "adf-png";
  AdfVolume a;
  try {
    a = parseAdf(YAML::LoadFile(yamlPath), fs::path(yamlPath).parent_path());
  } catch (const std::exception& e) {
    r.error = yamlPath + ": not a readable ADF volume file: " + e.what();
    return r;
  }
  // Slices 0.. until the first missing index, at most `count` (see the header comment).
  int slices = 0;
  std::error_code ec;
  while (slices < std::max(a.count, 0) && fs::exists(slicePath(a, slices), ec)) ++slices;
  if (slices == 0) {
    r.error = yamlPath + ": no slice images found (expected " + slicePath(a, 0).string() + "); check 'images: path/prefix/format'";
    return r;
  }
  int width = 0, height = 0;
  if (!readPngSize(slicePath(a, 0).string(), &width, &height, &r.error)) return r;
  ImageGeometry g;
  g.dims = {width, height, slices};
  for (int k = 0; k < 3; ++k) g.spacing[k] = a.dimensionsM[k] * 1000.0 / g.dims[k];
  std::string memoryError;
  if (!checkAllocation(g.voxelCount(), yamlPath, &memoryError)) {
    r.error = memoryError;
    return r;
  }

  auto d = std::make_shared<Dataset>();
  d->id = fs::path(yamlPath).filename().string();
  d->name = a.name;
  d->description = "FIVRS/AMBF volume " + a.name + " (" + std::to_string(slices) + " " + a.format + " slices)";
  d->modality = "SEG";
  d->sourcePath = yamlPath;
  d->format = "adf-png";
  d->image = std::make_shared<Volume>(g, ScalarType::UInt8);
  d->warnings.push_back({"no-geometry", "ADF volumes have no patient position or orientation: axes taken as L, P, S "
                                        "with the origin at the first voxel"});
  std::string tableName = "the built-in FIVRS anatomy colour table";
  const auto table = findColorTable(fs::path(yamlPath).parent_path(), &d->warnings, &tableName);

  // Pass 1: each voxel gets its colour's index + 1 in `colors` (0 = transparent); pass 2 turns
  // those into label values once every colour of the stack is known (StackColors.h).
  std::map<Rgba, uint8_t> indexOf;
  std::vector<StackColor> colors;
  uint8_t* out = d->image->data<uint8_t>();
  try {
    RgbaImage img;
    for (int k = 0; k < slices; ++k) {
      const std::string file = slicePath(a, k).string();
      std::string decodeError;
      if (!readPngRgba(file, &img, &decodeError)) throw std::runtime_error(decodeError);
      if (img.width != width || img.height != height)
        throw std::runtime_error(file + " is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                                 ", slice 0 is " + std::to_string(width) + "x" + std::to_string(height));
      for (int j = 0; j < height; ++j) {
        const uint8_t* row = img.row(j);
        uint8_t* dst = out + g.linearIndex(0, j, k);
        for (int i = 0; i < width; ++i) {
          const Rgba c{row[4 * i], row[4 * i + 1], row[4 * i + 2], row[4 * i + 3]};
          if (c[3] == 0) {
            dst[i] = 0;
            continue;
          }
          auto it = indexOf.find(c);
          if (it == indexOf.end()) {
            if (colors.size() == 255) throw std::runtime_error(file + ": more than 255 distinct colours: not a label stack");
            it = indexOf.emplace(c, static_cast<uint8_t>(colors.size() + 1)).first;
            colors.push_back({c, 0});
          }
          ++colors[it->second - 1u].voxels;
          dst[i] = it->second;
        }
      }
    }
  } catch (const std::exception& e) {
    r.error = std::string(e.what()) + "; the stack is damaged or not a FIVRS label stack";
    return r;
  }
  ResolvedStackColors resolved;
  try {
    resolved = resolveStackColors(colors, table ? &*table : nullptr, tableName);
  } catch (const std::exception& e) {
    r.error = yamlPath + ": " + e.what();
    return r;
  }
  uint8_t labelOfIndex[256] = {0};
  for (std::size_t i = 0; i < colors.size(); ++i) labelOfIndex[i + 1] = resolved.labelOf[i];
  for (std::size_t v = 0; v < g.voxelCount(); ++v) out[v] = labelOfIndex[out[v]];
  d->warnings.insert(d->warnings.end(), resolved.warnings.begin(), resolved.warnings.end());
  const std::vector<Segment>& segments = resolved.segments;
  // The image IS the label layer (one buffer, no copy).
  d->segmentation = std::make_shared<Segmentation>(g, 0);
  d->segmentation->addLayer(d->image);
  d->segmentation->segments() = segments;
  r.datasets.push_back(d);
  return r;
}

bool writeAdf(const Dataset& dataset, const std::string& yamlPath, std::string* error) {
  auto fail = [&](const std::string& m) { if (error) *error = m; return false; };
  if (!dataset.segmentation) return fail(yamlPath + ": the FIVRS format stores segmentations only; '" + dataset.name + "' has none");
  const Segmentation& seg = *dataset.segmentation;
  const ImageGeometry& g = seg.geometry();
  const fs::path yaml(yamlPath);
  const std::string stem = yaml.stem().string();
  const std::string sliceDirName = stem + "_slices";
  const fs::path sliceDir = yaml.parent_path() / sliceDirName;
  std::error_code ec;
  fs::create_directories(sliceDir, ec);
  if (ec) return fail(sliceDir.string() + ": cannot create the slice folder (" + ec.message() + ")");

  // Colour is the only identity in a PNG stack: give segments that share a colour distinct ones.
  ColorTable table;
  std::map<std::pair<int, int>, Rgba> colourOf;  // (layer, label) -> RGBA
  std::set<Rgba> used;
  for (const Segment& s : seg.segments()) {
    Rgba c{uint8_t(std::lround(s.color.r * 255)), uint8_t(std::lround(s.color.g * 255)), uint8_t(std::lround(s.color.b * 255)), 255};
    while (used.count(c)) c[2] = uint8_t((c[2] + 1) % 256);
    used.insert(c);
    colourOf[{s.layer, s.labelValue}] = c;
    ColorTableEntry entry{s.name, c, s.labelValue, s.material, s.hardness, s.critical};
    table.entries().push_back(entry);
  }
  RgbaImage slice;
  slice.width = g.dims[0];
  slice.height = g.dims[1];
  for (int k = 0; k < g.dims[2]; ++k) {
    slice.pixels.assign(std::size_t(slice.width) * std::size_t(slice.height) * 4, 0);
    for (int l = 0; l < seg.layerCount(); ++l) {  // later layers on top, as the views draw them
      const uint8_t* labels = seg.layer(l).data<uint8_t>();
      for (int j = 0; j < g.dims[1]; ++j) {
        uint8_t* row = slice.row(j);
        const uint8_t* src = labels + g.linearIndex(0, j, k);
        for (int i = 0; i < g.dims[0]; ++i)
          if (src[i])
            if (auto it = colourOf.find({l, src[i]}); it != colourOf.end()) std::copy(it->second.begin(), it->second.end(), row + 4 * i);
      }
    }
    const fs::path file = sliceDir / ("plane" + std::to_string(k) + ".png");
    std::string writeError;
    if (!writePngRgba(file.string(), slice, &writeError)) return fail(writeError);
  }
  if (!table.write((yaml.parent_path() / "labels.json").string(), error)) return false;

  std::string name = dataset.name.empty() ? stem : dataset.name;
  for (char& c : name) if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  std::ofstream out(yamlPath);
  out << "# AMBF Version: (0.1)\n# Written by the FIVRS Workstation from " << dataset.sourcePath << "\n"
      << "bodies: []\njoints: []\nvolumes: [VOLUME " << name << "]\n"
      << "high resolution path: ./meshes/high_res/\nlow resolution path: ./meshes/low_res/\n"
      << "ignore inter-collision: true\nnamespace: /ambf/env/\n\n"
      << "VOLUME " << name << ":\n  name: " << name << "\n"
      << "  location:\n    position: {x: 0.0, y: 0.0, z: 0.0}\n    orientation: {r: 0.0, p: 0.0, y: 0.0}\n"
      << "  scale: 1.0\n";
  out.precision(9);
  out << "  dimensions: {x: " << g.dims[0] * g.spacing[0] / 1000.0 << ", y: " << g.dims[1] * g.spacing[1] / 1000.0
      << ", z: " << g.dims[2] * g.spacing[2] / 1000.0 << "}\n"
      << "  images:\n    path: ./" << sliceDirName << "/\n    prefix: plane\n    format: png\n    count: " << g.dims[2] << "\n"
      << "  shaders:\n    path: ./shaders/volume/\n    vertex: shader.vs\n    fragment: shader.fs\n";
  if (!out) return fail(yamlPath + ": cannot write the ADF file; check free space and permissions");
  return true;
}

}  // namespace fivrs
