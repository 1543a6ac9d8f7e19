#include "CtPresets.h"

#include <algorithm>

namespace fivrs {

const std::vector<CtPreset>& ctPresets() {
  // Opacities are per voxel length. Thresholds follow the usual CT windows: air < -500 HU, fat
  // about -100, soft tissue 20..80, cancellous bone 200..400, cortical bone and otic capsule
  // above 700.
  static const std::vector<CtPreset> presets = {
      {"bone", "Bone",
       {{-1024, 0.55, 0.25, 0.15, 0.0},
        {200, 0.80, 0.60, 0.45, 0.0},
        {300, 0.90, 0.82, 0.68, 0.75},
        {1000, 1.00, 0.98, 0.92, 0.95},
        {3071, 1.00, 1.00, 1.00, 1.0}}},
      // Thin septa of the mastoid air cells and the ossicles must stay visible: a lower threshold
      // and only partial opacity, so the air cells read as a honeycomb rather than a solid block.
      {"temporal-bone", "Temporal bone",
       {{-1024, 0.0, 0.0, 0.0, 0.0},
        {100, 0.75, 0.45, 0.30, 0.0},
        {250, 0.92, 0.78, 0.60, 0.35},
        {700, 1.00, 0.95, 0.85, 0.80},
        {1600, 1.00, 1.00, 0.97, 0.95},
        {3071, 1.00, 1.00, 1.00, 1.0}}},
      {"soft-tissue", "Soft tissue",
       {{-1024, 0.0, 0.0, 0.0, 0.0},
        {-200, 0.85, 0.65, 0.45, 0.0},
        {-80, 0.90, 0.75, 0.55, 0.03},
        {40, 0.80, 0.30, 0.25, 0.10},
        {150, 0.85, 0.40, 0.35, 0.12},
        {300, 0.95, 0.90, 0.80, 0.70},
        {3071, 1.00, 1.00, 1.00, 0.9}}},
      {"skin", "Skin",
       {{-1024, 0.0, 0.0, 0.0, 0.0},
        {-450, 0.90, 0.70, 0.55, 0.0},
        {-300, 0.95, 0.75, 0.62, 0.85},
        {3071, 1.00, 0.85, 0.75, 0.95}}},
      {"vessels", "Contrast vessels",
       {{-1024, 0.0, 0.0, 0.0, 0.0},
        {150, 0.70, 0.10, 0.10, 0.0},
        {250, 0.90, 0.20, 0.15, 0.60},
        {600, 1.00, 0.85, 0.80, 0.85},
        {3071, 1.00, 1.00, 1.00, 0.95}}},
  };
  return presets;
}

const CtPreset* findCtPreset(const std::string& name) {
  for (const CtPreset& p : ctPresets())
    if (p.name == name) return &p;
  return nullptr;
}

std::string ctPresetNames() {
  std::string names;
  for (const CtPreset& p : ctPresets()) names += (names.empty() ? "" : ", ") + p.name;
  return names;
}

std::vector<TransferPoint> effectiveTransfer(const RenderSettings& s) {
  if (!s.transfer.empty()) return s.transfer;
  const CtPreset* p = findCtPreset(s.preset);
  return (p ? p : &ctPresets().front())->points;
}

TransferPoint evaluateTransfer(const std::vector<TransferPoint>& points, double value) {
  if (points.empty()) return {value, 0, 0, 0, 0};
  if (value <= points.front().value) return {value, points.front().r, points.front().g, points.front().b, points.front().opacity};
  if (value >= points.back().value) return {value, points.back().r, points.back().g, points.back().b, points.back().opacity};
  const auto hi = std::upper_bound(points.begin(), points.end(), value,
                                   [](double v, const TransferPoint& p) { return v < p.value; });
  const TransferPoint& b = *hi;
  const TransferPoint& a = *(hi - 1);
  const double t = b.value > a.value ? (value - a.value) / (b.value - a.value) : 0.0;
  auto mix = [t](double x, double y) { return x + (y - x) * t; };
  return {value, mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.opacity, b.opacity)};
}

TransferTable buildTransferTable(const std::vector<TransferPoint>& points, double lo, double hi) {
  std::vector<TransferPoint> sorted = points;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const TransferPoint& a, const TransferPoint& b) { return a.value < b.value; });
  TransferTable table{};
  for (int i = 0; i < 256; ++i) {
    const TransferPoint p = evaluateTransfer(sorted, lo + (hi - lo) * i / 255.0);
    table[i] = {float(std::clamp(p.r, 0.0, 1.0)), float(std::clamp(p.g, 0.0, 1.0)),
                float(std::clamp(p.b, 0.0, 1.0)), float(std::clamp(p.opacity, 0.0, 1.0))};
  }
  return table;
}

}  // namespace fivrs
