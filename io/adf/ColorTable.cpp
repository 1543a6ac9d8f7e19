#include "ColorTable.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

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

}  // namespace fivrs
