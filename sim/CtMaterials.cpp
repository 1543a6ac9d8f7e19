#include "CtMaterials.h"

#include "BoneDensity.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fivrs::sim {

namespace {

// Shown like the materials they are: soft tissue pink, bone from ivory to white.
const Color kColors[] = {{0.87, 0.58, 0.55}, {0.93, 0.86, 0.62}, {0.95, 0.93, 0.85}, {0.85, 0.92, 1.0}};

}  // namespace

CtMaterialTable CtMaterialTable::defaults() {
  CtMaterialTable t;
  t.classes = {{"Soft tissue", -1000.0, 0.35},
               {"Cancellous bone", 300.0, 0.7},
               {"Cortical bone", 800.0, 1.0},
               {"Dense bone (otic capsule)", 1600.0, 1.4}};
  return t;
}

std::string CtMaterialTable::problem() const {
  if (!(tissueHu > airHu)) return "tissue_hu must be above air_hu";
  if (classes.empty()) return "the table needs at least one material class";
  if (classes.size() > 254) return "at most 254 material classes";
  for (std::size_t i = 0; i < classes.size(); ++i) {
    if (classes[i].name.empty()) return "class " + std::to_string(i + 1) + " has no name";
    if (!(classes[i].hardness > 0.0) || !std::isfinite(classes[i].hardness))
      return "class '" + classes[i].name + "': hardness must be a number above 0";
    if (i > 0 && !(classes[i].minHu > classes[i - 1].minHu))
      return "class '" + classes[i].name + "': min_hu must be above the previous class's";
  }
  return {};
}

bool CtMaterialTable::fromJson(const std::string& text, CtMaterialTable* table, std::string* error) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    *error = std::string("not JSON: ") + e.what();
    return false;
  }
  CtMaterialTable t = defaults();
  try {
    if (!j.is_object()) throw std::invalid_argument("the table must be a JSON object");
    if (j.contains("air_hu")) t.airHu = j.at("air_hu").get<double>();
    if (j.contains("tissue_hu")) t.tissueHu = j.at("tissue_hu").get<double>();
    if (j.contains("classes")) {
      t.classes.clear();
      for (const auto& c : j.at("classes")) {
        CtMaterialClass m;
        m.name = c.at("name").get<std::string>();
        m.minHu = c.at("min_hu").get<double>();
        m.hardness = c.at("hardness").get<double>();
        t.classes.push_back(m);
      }
    }
  } catch (const std::exception& e) {
    *error = std::string("CT material table: ") + e.what() + " (fields: air_hu, tissue_hu, classes [name, min_hu, hardness])";
    return false;
  }
  if (const std::string why = t.problem(); !why.empty()) {
    *error = "CT material table: " + why;
    return false;
  }
  *table = t;
  return true;
}

std::string CtMaterialTable::toJson() const {
  nlohmann::json classesJson = nlohmann::json::array();
  for (const CtMaterialClass& c : classes) classesJson.push_back({{"name", c.name}, {"min_hu", c.minHu}, {"hardness", c.hardness}});
  return nlohmann::json{{"air_hu", airHu}, {"tissue_hu", tissueHu}, {"classes", classesJson}}.dump(2);
}

std::string ctDrillProblem(const Dataset& d) {
  const std::string why = hounsfieldProblem(d);
  if (why.empty()) return {};
  return "it has no segmentation, and " + why +
         ": only a CT's Hounsfield units say where bone is; segment it first (segment editor)";
}

std::shared_ptr<Dataset> drillableFromCt(const Dataset& ct, const CtMaterialTable& table) {
  if (const std::string why = ctDrillProblem(ct); !why.empty()) throw std::invalid_argument(why);
  if (const std::string why = table.problem(); !why.empty()) throw std::invalid_argument("CT material table: " + why);
  const ImageGeometry& g = ct.geometry();
  const std::size_t n = g.voxelCount();
  auto labels = std::make_shared<Volume>(g, ScalarType::UInt8);
  auto occupancy = std::make_shared<Volume>(g, ScalarType::UInt8);
  uint8_t* label = labels->data<uint8_t>();
  uint8_t* occ = occupancy->data<uint8_t>();
  std::vector<bool> used(table.classes.size(), false);
  const double span = table.tissueHu - table.airHu;
  dispatchScalars(*ct.image, [&](const auto* hu) {
    for (std::size_t v = 0; v < n; ++v) {
      const double h = static_cast<double>(hu[v]);
      const double fraction = std::clamp((h - table.airHu) / span, 0.0, 1.0);
      if (!(fraction >= 0.5)) continue;  // mostly air (NaN too): not material
      std::size_t c = 0;
      while (c + 1 < table.classes.size() && h >= table.classes[c + 1].minHu) ++c;
      label[v] = static_cast<uint8_t>(c + 1);
      occ[v] = static_cast<uint8_t>(std::lround(fraction * 255.0));
      used[c] = true;
    }
  });
  auto seg = std::make_shared<Segmentation>(g, 0);
  seg->addLayer(labels);
  for (std::size_t c = 0; c < table.classes.size(); ++c) {
    if (!used[c]) continue;
    const CtMaterialClass& m = table.classes[c];
    Segment s;
    s.id = "ct_material_" + std::to_string(c + 1);
    const std::string upper = c + 1 < table.classes.size() ? huText(table.classes[c + 1].minHu) : "";
    s.name = m.name + " (CT " + (c == 0 ? "up" : huText(m.minHu)) + (upper.empty() ? "+" : " to " + upper) + " HU)";
    if (c == 0) s.name = m.name + " (CT up to " + (upper.empty() ? "any" : upper) + " HU)";
    s.labelValue = static_cast<int>(c + 1);
    s.color = kColors[std::min<std::size_t>(c, std::size(kColors) - 1)];
    s.material = defaultTissueMaterial(m.name);
    s.hardness = m.hardness;  // the table's classes carry their own hardness
    s.critical = false;
    seg->segments().push_back(s);
  }
  auto out = std::make_shared<Dataset>(ct);
  out->segmentation = seg;
  out->occupancy = occupancy;
  out->warnings.push_back({"ct-materials", "no segmentation: the material to drill comes from Hounsfield units "
                                           "(soft tissue to dense bone); no critical structures are known, so no warning "
                                           "will sound near a nerve or vessel"});
  return out;
}

}  // namespace fivrs::sim
