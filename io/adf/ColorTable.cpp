#include "ColorTable.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/FivrsAnatomyTable.h"

namespace fivrs {

std::optional<ColorTable> ColorTable::read(const std::string& path, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    if (error) *error = path + ": cannot open the colour table";
    return std::nullopt;
  }
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    ColorTable table;
    for (const auto& e : j.at("labels")) {
      ColorTableEntry entry;
      entry.name = e.at("name").get<std::string>();
      const auto& c = e.at("rgba");
      if (!c.is_array() || c.size() != 4) throw std::runtime_error("rgba of '" + entry.name + "' is not 4 numbers");
      for (int k = 0; k < 4; ++k) {
        const int v = c.at(static_cast<std::size_t>(k)).get<int>();
        if (v < 0 || v > 255) throw std::runtime_error("rgba of '" + entry.name + "' is outside 0..255");
        entry.rgba[static_cast<std::size_t>(k)] = static_cast<uint8_t>(v);
      }
      if (e.contains("label_value")) entry.labelValue = e.at("label_value").get<int>();
      if (e.contains("material")) {
        const std::string word = e.at("material").get<std::string>();
        entry.material = tissueMaterialFromKey(word);
        if (!entry.material)
          throw std::runtime_error("material of '" + entry.name + "' is '" + word +
                                   "'; use bone, otic_capsule, soft_tissue, nerve, vessel or air");
      }
      if (e.contains("hardness")) {
        const double h = e.at("hardness").get<double>();
        if (!(h > 0.0) || !std::isfinite(h)) throw std::runtime_error("hardness of '" + entry.name + "' must be a positive number");
        entry.hardness = h;
      }
      if (e.contains("critical")) entry.critical = e.at("critical").get<bool>();
      table.entries_.push_back(entry);
    }
    return table;
  } catch (const std::exception& e) {
    if (error) *error = path + ": not a colour table (" + e.what() + "); expected {\"labels\": [{\"name\", \"rgba\"}]}";
    return std::nullopt;
  }
}

bool ColorTable::write(const std::string& path, std::string* error) const {
  nlohmann::json labels = nlohmann::json::array();
  for (const auto& e : entries_) {
    nlohmann::json o{{"name", e.name}, {"rgba", {e.rgba[0], e.rgba[1], e.rgba[2], e.rgba[3]}}};
    if (e.labelValue > 0) o["label_value"] = e.labelValue;
    if (e.material) o["material"] = tissueMaterialKey(*e.material);
    if (e.hardness) o["hardness"] = *e.hardness;
    if (e.critical) o["critical"] = *e.critical;
    labels.push_back(o);
  }
  std::ofstream out(path);
  out << nlohmann::json{{"labels", labels}}.dump(1) << "\n";
  if (!out) {
    if (error) *error = path + ": cannot write the colour table; check the folder is writable";
    return false;
  }
  return true;
}

ColorTable ColorTable::fivrsAnatomy() {
  ColorTable t;
  for (const FivrsAnatomyEntry& e : fivrsAnatomyTable()) {
    ColorTableEntry entry;
    entry.name = e.name;
    entry.rgba = e.rgba;
    entry.material = e.material;
    t.entries_.push_back(entry);
  }
  return t;
}

int ColorTable::find(const std::array<uint8_t, 4>& rgba) const {
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].rgba == rgba) return static_cast<int>(i);
  return -1;
}

int ColorTable::nearest(const std::array<uint8_t, 4>& rgba, double maxDistance) const {
  int best = -1;
  double bestD = maxDistance;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const auto& c = entries_[i].rgba;
    if (c[3] < 255) continue;
    const double d = std::sqrt(std::pow(c[0] - rgba[0], 2) + std::pow(c[1] - rgba[1], 2) + std::pow(c[2] - rgba[2], 2));
    if (d <= bestD) {
      bestD = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

int ColorTable::artefactOf(const std::array<uint8_t, 4>& rgba) const {
  if (rgba[3] != 254) return -1;
  static constexpr int kShift[3] = {1, 6, 36};
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const auto& c = entries_[i].rgba;
    if (c[3] < 255) continue;
    bool close = true;
    for (int k = 0; k < 3 && close; ++k) {
      const int d = (rgba[k] + kShift[k] - c[k] + 512) % 256;  // 0..255, wrapping
      close = std::min(d, 256 - d) <= kArtefactTolerance;
    }
    if (close) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace fivrs
