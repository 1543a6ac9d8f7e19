#pragma once
// Names for the RGBA colours of a FIVRS/AMBF PNG stack. The simulator keeps segment identity only
// as colour; the JHU/LCSR anatomy table (labels.json beside the data) gives the names back.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/Segment.h"

namespace fivrs {

struct ColorTableEntry {
  std::string name;
  std::array<uint8_t, 4> rgba{0, 0, 0, 0};
  int labelValue = 0;  // 0: not stored; the reader then numbers entries in table order
  // Written by the workstation ("material", "hardness", "critical"); a table without them leaves
  // the defaults of the name (core/Segment.h) in place.
  std::optional<TissueMaterial> material;
  std::optional<double> hardness;
  std::optional<bool> critical;
};

class ColorTable {
 public:
  // Reads {"labels": [{"name": ..., "rgba": [r, g, b, a], "label_value": n?, "material": "nerve"?,
  // "hardness": 0.35?, "critical": true?}, ...]}. On failure returns nullopt and sets *error to
  // "<file>: <what is wrong>".
  static std::optional<ColorTable> read(const std::string& path, std::string* error);
  bool write(const std::string& path, std::string* error) const;

  // The built-in FIVRS anatomy colour table (core/FivrsAnatomyTable.h) with its materials.
  static ColorTable fivrsAnatomy();

  std::vector<ColorTableEntry>& entries() { return entries_; }
  const std::vector<ColorTableEntry>& entries() const { return entries_; }

  // Index of the entry with exactly this colour, or -1.
  int find(const std::array<uint8_t, 4>& rgba) const;
  // Index of the opaque entry closest in RGB within maxDistance (0..441), or -1. Used for the
  // alpha-254 near-duplicates that the seg.nrrd to PNG conversion left in FIVRS stacks.
  int nearest(const std::array<uint8_t, 4>& rgba, double maxDistance) const;
  // Index of the opaque entry this colour is a PNG artefact of, or -1. FIVRS's seg.nrrd to PNG
  // conversion left alpha-254 copies of its colours shifted by (-1, -6, -36) in 8-bit arithmetic
  // that wraps (Chorda_Tympani's blue 29 became 249): ear3's labels.json lists eight, all of them
  // this shift within a level. Plain RGB distance cannot see the wrapped ones (Chorda_Tympani's is
  // 220 away) and would pull in unrelated colours at the artefacts' 37, so the match undoes the
  // shift and allows kArtefactTolerance levels (wrapping) per channel.
  int artefactOf(const std::array<uint8_t, 4>& rgba) const;
  static constexpr int kArtefactTolerance = 2;

 private:
  std::vector<ColorTableEntry> entries_;
};

}  // namespace fivrs
