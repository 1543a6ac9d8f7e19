#include "StackColors.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>

namespace fivrs {

namespace {

using Rgba = std::array<uint8_t, 4>;

// Opaque colours this close to an entry (RGB distance, 0..441) are the entry re-quantised.
constexpr double kNearDistance = 12.0;

Color toColor(const Rgba& c) { return {c[0] / 255.0, c[1] / 255.0, c[2] / 255.0}; }

std::string rgbaText(const Rgba& c) {
  return std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]) + " " + std::to_string(c[3]);
}

// A table entry's label: its stored value, else its rank among the opaque entries (FIVRS tables
// list "Empty/air" first, so Bone becomes 1).
int tableLabel(const ColorTable& t, std::size_t entry) {
  if (t.entries()[entry].labelValue > 0) return t.entries()[entry].labelValue;
  int rank = 0;
  for (std::size_t i = 0; i <= entry; ++i) rank += t.entries()[i].rgba[3] > 0 ? 1 : 0;
  return rank;
}

// -1 when no entry explains the colour; *merged says it was not an exact match.
int entryOf(const ColorTable& t, const Rgba& c, bool* merged) {
  int entry = t.find(c);
  *merged = false;
  if (entry >= 0) return entry;
  entry = t.artefactOf(c);
  if (entry < 0 && c[3] >= 250) entry = t.nearest(c, kNearDistance);
  *merged = entry >= 0;
  return entry;
}

Segment segmentOfEntry(const ColorTableEntry& e, int label) {
  Segment s;
  s.name = e.name;
  s.color = toColor(e.rgba);
  s.labelValue = label;
  s.id = "Segment_" + std::to_string(label);
  applyTissueDefaults(s);
  // What the table says explicitly wins over the name's defaults.
  if (e.material) setTissueMaterial(s, *e.material);
  if (e.hardness) s.hardness = *e.hardness;
  if (e.critical) s.critical = *e.critical;
  return s;
}

}  // namespace

ResolvedStackColors resolveStackColors(const std::vector<StackColor>& colors, const ColorTable* fileTable,
                                       const std::string& tableName) {
  const ColorTable builtIn = ColorTable::fivrsAnatomy();
  const ColorTable& table = fileTable ? *fileTable : builtIn;
  ResolvedStackColors out;
  out.labelOf.assign(colors.size(), 0);

  std::vector<int> entries(colors.size(), -1);
  std::size_t painted = 0, explained = 0, mergedColors = 0, mergedVoxels = 0;
  for (std::size_t i = 0; i < colors.size(); ++i) {
    bool merged = false;
    entries[i] = entryOf(table, colors[i].rgba, &merged);
    painted += colors[i].voxels;
    if (entries[i] >= 0) explained += colors[i].voxels;
    if (merged) {
      ++mergedColors;
      mergedVoxels += colors[i].voxels;
    }
  }
  const bool paintedWithTable = explained > 0 && 2 * explained >= painted;

  int nextFreeLabel = 1;
  for (std::size_t e = 0; e < table.entries().size(); ++e) nextFreeLabel = std::max(nextFreeLabel, tableLabel(table, e) + 1);
  std::map<int, Segment> byLabel;
  std::vector<std::size_t> unknown;
  for (std::size_t i = 0; i < colors.size(); ++i) {
    const Rgba& c = colors[i].rgba;
    if (entries[i] >= 0) {
      const auto e = static_cast<std::size_t>(entries[i]);
      const int label = tableLabel(table, e);
      if (label < 1 || label > 255)
        throw std::runtime_error(tableName + ": the label value of '" + table.entries()[e].name + "' is outside 1..255");
      if (!byLabel.count(label)) byLabel[label] = segmentOfEntry(table.entries()[e], label);
      out.labelOf[i] = static_cast<uint8_t>(label);
    } else if (paintedWithTable) {
      unknown.push_back(i);
    } else {
      if (nextFreeLabel > 255) throw std::runtime_error("more than 255 distinct colours: not a label stack");
      Segment s;
      char hex[16];
      std::snprintf(hex, sizeof hex, "%02x%02x%02x", c[0], c[1], c[2]);
      s.name = std::string("Segment_") + hex;
      s.color = toColor(c);
      s.labelValue = nextFreeLabel++;
      s.id = "Segment_" + std::to_string(s.labelValue);
      applyTissueDefaults(s);
      out.labelOf[i] = static_cast<uint8_t>(s.labelValue);
      byLabel[s.labelValue] = s;
    }
  }
  for (auto& [label, s] : byLabel) out.segments.push_back(s);

  if (!fileTable && paintedWithTable)
    out.warnings.push_back({"builtin-color-table", "no labels.json beside the volume: names and materials from the "
                                                   "built-in FIVRS anatomy colour table"});
  if (mergedColors > 0)
    out.warnings.push_back({"merged-colors", std::to_string(mergedColors) + " near-duplicate colour(s) (" +
                                                 std::to_string(mergedVoxels) + " voxels, PNG artefacts) joined the "
                                                 "named segment they copy"});
  if (!unknown.empty()) {
    std::sort(unknown.begin(), unknown.end(), [&](std::size_t a, std::size_t b) { return colors[a].voxels > colors[b].voxels; });
    std::size_t voxels = 0;
    std::string list;
    for (std::size_t n = 0; n < unknown.size(); ++n) {
      voxels += colors[unknown[n]].voxels;
      if (n < 8) list += (n ? ", " : "") + std::string("RGBA ") + rgbaText(colors[unknown[n]].rgba) + " (" +
                         std::to_string(colors[unknown[n]].voxels) + " voxels)";
    }
    if (unknown.size() > 8) list += ", ...";
    out.warnings.push_back({"unknown-colors", std::to_string(unknown.size()) + " colour(s) that " + tableName +
                                                  " does not name, " + std::to_string(voxels) +
                                                  " voxels, left as background: " + list +
                                                  "; add them to a labels.json beside the volume to keep them"});
  }
  return out;
}

}  // namespace fivrs
