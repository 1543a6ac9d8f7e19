#pragma once
// Names for the RGBA colours of a FIVRS/AMBF PNG stack. The simulator keeps segment identity only
// as colour; the JHU/LCSR anatomy table (labels.json beside the data) gives the names back.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fivrs {

struct ColorTableEntry {
  std::string name;
  std::array<uint8_t, 4> rgba{0, 0, 0, 0};
  int labelValue = 0;  // 0: not stored; the reader then numbers entries in table order
};

class ColorTable {
 public:
  // Reads {"labels": [{"name": ..., "rgba": [r, g, b, a], "label_value": n?}, ...]}. On failure
  // returns nullopt and sets *error to "<file>: <what is wrong>".
  static std::optional<ColorTable> read(const std::string& path, std::string* error);
  bool write(const std::string& path, std::string* error) const;

  std::vector<ColorTableEntry>& entries() { return entries_; }
  const std::vector<ColorTableEntry>& entries() const { return entries_; }

  // Index of the entry with exactly this colour, or -1.
  int find(const std::array<uint8_t, 4>& rgba) const;
  // Index of the opaque entry closest in RGB within maxDistance (0..441), or -1. Used for the
  // alpha-254 near-duplicates that the seg.nrrd to PNG conversion left in FIVRS stacks.
  int nearest(const std::array<uint8_t, 4>& rgba, double maxDistance) const;

 private:
  std::vector<ColorTableEntry> entries_;
};

}  // namespace fivrs
