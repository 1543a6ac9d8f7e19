#include "RenderSettings.h"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace fivrs {

namespace {

template <typename E, std::size_t N>
bool parseName(const std::string& s, const std::array<std::pair<const char*, E>, N>& names, E* out) {
  for (const auto& [name, value] : names)
    if (s == name) {
      *out = value;
      return true;
    }
  return false;
}

const std::array<std::pair<const char*, RenderMode>, 3> kModes{{
    {"labels", RenderMode::Labels}, {"labels-ct", RenderMode::LabelsOverCt}, {"dvr", RenderMode::Dvr}}};
const std::array<std::pair<const char*, SmoothingMethod>, 2> kMethods{{
    {"fivrs", SmoothingMethod::Fivrs}, {"fast", SmoothingMethod::Fast}}};
const std::array<std::pair<const char*, Lighting>, 3> kLightings{{
    {"phong", Lighting::Phong}, {"matcap", Lighting::Matcap}, {"lightmap", Lighting::Lightmap}}};
const std::array<std::pair<const char*, ShadowMethod>, 2> kShadowMethods{{
    {"map", ShadowMethod::Map}, {"raymarch", ShadowMethod::RayMarched}}};
const std::array<std::pair<const char*, Background>, 4> kBackgrounds{{
    {"gradient", Background::Gradient}, {"black", Background::Black}, {"grey", Background::Grey},
    {"white", Background::White}}};

template <typename E, std::size_t N>
const char* nameOf(E v, const std::array<std::pair<const char*, E>, N>& names) {
  for (const auto& [name, value] : names)
    if (value == v) return name;
  return names[0].first;
}

// Reads j[key] into *v when present and of the right kind; anything else leaves *v alone.
template <typename T> void read(const nlohmann::json& j, const char* key, T* v) {
  const auto it = j.find(key);
  if (it == j.end()) return;
  if constexpr (std::is_same_v<T, bool>) {
    if (it->is_boolean()) *v = it->get<bool>();
  } else if constexpr (std::is_arithmetic_v<T>) {
    if (it->is_number()) *v = it->get<T>();
  } else {
    if (it->is_string()) *v = it->get<T>();
  }
}

}  // namespace

bool RenderSettings::operator==(const RenderSettings& o) const {
  return mode == o.mode && preset == o.preset && transfer == o.transfer &&
         smoothingMethod == o.smoothingMethod && smoothingN == o.smoothingN &&
         shadows == o.shadows && shadowSoftness == o.shadowSoftness && shadowMethod == o.shadowMethod &&
         lighting == o.lighting &&
         sampleDistance == o.sampleDistance && background == o.background &&
         cropEnabled == o.cropEnabled && crop == o.crop && ctOverlayOpacity == o.ctOverlayOpacity;
}

int RenderSettings::effectiveSmoothingN() const {
  return smoothingN <= 0 ? 0 : std::min(smoothingN, kMaxSmoothingN);
}

const char* toString(RenderMode m) { return nameOf(m, kModes); }
const char* toString(SmoothingMethod m) { return nameOf(m, kMethods); }
const char* toString(Lighting l) { return nameOf(l, kLightings); }
const char* toString(ShadowMethod m) { return nameOf(m, kShadowMethods); }
const char* toString(Background b) { return nameOf(b, kBackgrounds); }
bool parseRenderMode(const std::string& s, RenderMode* out) { return parseName(s, kModes, out); }
bool parseSmoothingMethod(const std::string& s, SmoothingMethod* out) {
  return parseName(s, kMethods, out);
}
bool parseLighting(const std::string& s, Lighting* out) { return parseName(s, kLightings, out); }
bool parseShadowMethod(const std::string& s, ShadowMethod* out) { return parseName(s, kShadowMethods, out); }
bool parseBackground(const std::string& s, Background* out) {
  return parseName(s, kBackgrounds, out);
}

std::string toJson(const RenderSettings& s) {
  nlohmann::json j;
  j["mode"] = toString(s.mode);
  j["preset"] = s.preset;
  auto points = nlohmann::json::array();
  for (const TransferPoint& p : s.transfer)
    points.push_back({p.value, p.r, p.g, p.b, p.opacity});
  j["transfer"] = points;
  j["smoothing_method"] = toString(s.smoothingMethod);
  j["smoothing_n"] = s.smoothingN;
  j["shadows"] = s.shadows;
  j["shadow_softness"] = s.shadowSoftness;
  j["shadow_method"] = toString(s.shadowMethod);
  j["lighting"] = toString(s.lighting);
  j["sample_distance_mm"] = s.sampleDistance;
  j["background"] = toString(s.background);
  j["crop_enabled"] = s.cropEnabled;
  j["crop"] = s.crop;
  j["ct_overlay_opacity"] = s.ctOverlayOpacity;
  return j.dump();
}

bool fromJson(const std::string& text, RenderSettings* out) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return false;
  std::string name;
  read(j, "mode", &name);
  parseRenderMode(name, &out->mode);
  read(j, "preset", &out->preset);
  if (const auto it = j.find("transfer"); it != j.end() && it->is_array()) {
    std::vector<TransferPoint> points;
    for (const auto& p : *it)
      if (p.is_array() && p.size() == 5 && std::all_of(p.begin(), p.end(), [](auto& x) { return x.is_number(); }))
        points.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>(),
                          p[3].get<double>(), p[4].get<double>()});
    out->transfer = points;
  }
  name.clear();
  read(j, "smoothing_method", &name);
  parseSmoothingMethod(name, &out->smoothingMethod);
  read(j, "smoothing_n", &out->smoothingN);
  out->smoothingN = std::clamp(out->smoothingN, 0, kMaxSmoothingN);
  read(j, "shadows", &out->shadows);
  read(j, "shadow_softness", &out->shadowSoftness);
  name.clear();
  read(j, "shadow_method", &name);
  parseShadowMethod(name, &out->shadowMethod);
  name.clear();
  read(j, "lighting", &name);
  parseLighting(name, &out->lighting);
  read(j, "sample_distance_mm", &out->sampleDistance);
  name.clear();
  read(j, "background", &name);
  parseBackground(name, &out->background);
  read(j, "crop_enabled", &out->cropEnabled);
  if (const auto it = j.find("crop"); it != j.end() && it->is_array() && it->size() == 6) {
    for (int a = 0; a < 6; ++a)
      if ((*it)[a].is_number()) out->crop[a] = std::clamp((*it)[a].get<double>(), 0.0, 1.0);
  }
  read(j, "ct_overlay_opacity", &out->ctOverlayOpacity);
  return true;
}

}  // namespace fivrs
