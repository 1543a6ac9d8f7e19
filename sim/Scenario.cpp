#include "Scenario.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fivrs::sim {

namespace {
using nlohmann::json;

Vec3 readVec3(const json& w, const char* key, std::size_t index) {
  const auto it = w.find(key);
  if (it == w.end() || !it->is_array() || it->size() != 3)
    throw std::runtime_error("waypoint " + std::to_string(index) + ": \"" + key + "\" must be [x, y, z]");
  Vec3 v;
  for (int a = 0; a < 3; ++a) {
    if (!(*it)[a].is_number())
      throw std::runtime_error("waypoint " + std::to_string(index) + ": \"" + key + "\" must hold numbers");
    v[a] = (*it)[a].get<double>();
    if (!std::isfinite(v[a])) throw std::runtime_error("waypoint " + std::to_string(index) + ": \"" + key + "\" is not finite");
  }
  return v;
}

Waypoint readWaypoint(const json& w, std::size_t i, const Waypoint* previous) {
  if (!w.is_object()) throw std::runtime_error("waypoint " + std::to_string(i) + " is not an object");
  Waypoint p = previous ? *previous : Waypoint{};
  const std::string where = "waypoint " + std::to_string(i);
  if (!w.contains("t") || !w["t"].is_number()) throw std::runtime_error(where + ": \"t\" (seconds) is missing");
  p.t = w["t"].get<double>();
  if (!std::isfinite(p.t) || p.t < 0) throw std::runtime_error(where + ": \"t\" must be a time >= 0");
  if (previous && p.t < previous->t) throw std::runtime_error(where + ": times must not decrease");
  if (w.contains("tip") || !previous) p.tip = readVec3(w, "tip", i);
  if (w.contains("axis")) p.axis = readVec3(w, "axis", i);
  if (std::hypot(p.axis[0], p.axis[1], p.axis[2]) < 1e-9) throw std::runtime_error(where + ": \"axis\" is zero");
  if (w.contains("drill_on")) {
    if (!w["drill_on"].is_boolean()) throw std::runtime_error(where + ": \"drill_on\" must be true or false");
    p.drillOn = w["drill_on"].get<bool>();
  }
  if (w.contains("irrigation")) {
    if (!w["irrigation"].is_boolean()) throw std::runtime_error(where + ": \"irrigation\" must be true or false");
    p.irrigation = w["irrigation"].get<bool>();
  }
  if (w.contains("burr_mm")) {
    if (!w["burr_mm"].is_number()) throw std::runtime_error(where + ": \"burr_mm\" must be a number");
    p.burr.diameterMm = w["burr_mm"].get<double>();
    if (!(p.burr.diameterMm > 0 && p.burr.diameterMm <= 10))
      throw std::runtime_error(where + ": \"burr_mm\" must be a diameter in (0, 10] mm");
  }
  if (w.contains("burr_type")) {
    const auto type = w["burr_type"].is_string() ? parseBurrType(w["burr_type"].get<std::string>()) : std::nullopt;
    if (!type) throw std::runtime_error(where + ": \"burr_type\" must be \"cutting\" or \"diamond\"");
    p.burr.type = *type;
  }
  if (w.contains("speed")) {
    if (!w["speed"].is_number()) throw std::runtime_error(where + ": \"speed\" must be a number");
    p.speed = w["speed"].get<double>();
    if (!(p.speed >= 0 && p.speed <= 1)) throw std::runtime_error(where + ": \"speed\" must be in 0..1");
  }
  return p;
}
}  // namespace

Scenario parseScenario(const std::string& text) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) throw std::runtime_error("the scenario must be a JSON object");
  Scenario s;
  if (doc.contains("rate_hz")) {
    if (!doc["rate_hz"].is_number()) throw std::runtime_error("\"rate_hz\" must be a number");
    s.rateHz = doc["rate_hz"].get<double>();
    if (!(s.rateHz >= 100 && s.rateHz <= 20000)) throw std::runtime_error("\"rate_hz\" must be in 100..20000");
  }
  if (!doc.contains("waypoints") || !doc["waypoints"].is_array() || doc["waypoints"].empty())
    throw std::runtime_error("\"waypoints\" must be a non-empty array");
  const json& list = doc["waypoints"];
  for (std::size_t i = 0; i < list.size(); ++i)
    s.waypoints.push_back(readWaypoint(list[i], i, s.waypoints.empty() ? nullptr : &s.waypoints.back()));
  return s;
}

Scenario loadScenario(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parseScenario(text.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

DrillInput Scenario::inputAt(double t, Burr* burr) const {
  DrillInput in;
  if (waypoints.empty()) return in;
  // The segment [a, b] holding t; commands come from a.
  std::size_t b = std::upper_bound(waypoints.begin(), waypoints.end(), t,
                                   [](double value, const Waypoint& w) { return value < w.t; }) -
                  waypoints.begin();
  const Waypoint& a = waypoints[b == 0 ? 0 : b - 1];
  const Waypoint& c = waypoints[std::min(b, waypoints.size() - 1)];
  const double span = c.t - a.t;
  const double f = span > 0 ? std::clamp((t - a.t) / span, 0.0, 1.0) : 0.0;
  Vec3 tip, axis;
  for (int q = 0; q < 3; ++q) {
    tip[q] = a.tip[q] + f * (c.tip[q] - a.tip[q]);
    axis[q] = a.axis[q] + f * (c.axis[q] - a.axis[q]);
  }
  if (std::hypot(axis[0], axis[1], axis[2]) < 1e-9) axis = a.axis;
  in.goal = Pose::fromTipAndAxis(tip, axis);
  in.speed = a.speed + f * (c.speed - a.speed);
  in.drillOn = a.drillOn;
  in.irrigation = a.irrigation;
  if (burr) *burr = a.burr;
  return in;
}

}  // namespace fivrs::sim
