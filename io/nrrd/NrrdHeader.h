#pragma once
// The header of a .nrrd/.nhdr file (teem's format, http://teem.sourceforge.net/nrrd/format.html):
// its "field: value" and "key:=value" lines, then the same fields typed (NrrdInfo), plus the
// number and text formatting the writers use so that written files look like teem's and 3D
// Slicer's. Nothing here touches voxel data.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "NrrdText.h"
#include "core/Volume.h"

namespace fivrs {

enum class NrrdEncoding { Raw, Gzip, Bzip2, Ascii, Hex };

// The lines of a header as written, in file order.
struct NrrdHeaderText {
  int version = 0;  // the X of the NRRD000X magic
  // Canonical field name (lower case, no spaces: "spacedirections") and its value.
  std::vector<std::pair<std::string, std::string>> fields;
  // key:=value pairs, values unescaped ("\n" -> newline, "\\" -> backslash).
  std::vector<std::pair<std::string, std::string>> keyValues;
  // File names on the lines after "data file: LIST".
  std::vector<std::string> dataFileList;
  // Bytes from the start of the file to the first data byte (just after the blank line).
  std::uint64_t headerBytes = 0;

  const std::string* field(const std::string& canonicalName) const;
  const std::string* keyValue(const std::string& key) const;
};

// Reads the header at the start of `path` (up to the blank line, or the whole file for a
// detached .nhdr). Refuses files without the NRRD magic and headers over 64 MiB, so that a
// binary file named .nrrd is not read whole. `why` gets the reason without the path.
bool readNrrdHeaderText(const std::string& path, NrrdHeaderText* out, std::string* why);
// Same from bytes already in memory (the fuzz target and tests use it).
bool parseNrrdHeaderText(const char* data, std::size_t size, bool atEndOfFile,
                         NrrdHeaderText* out, std::string* why);

// The header fields this reader acts on, typed and checked against each other.
struct NrrdInfo {
  ScalarType type = ScalarType::UInt8;
  std::string typeName;  // as written in the header ("short", "unsigned char", ...)
  int dimension = 0;
  std::vector<std::uint64_t> sizes;
  NrrdEncoding encoding = NrrdEncoding::Raw;
  bool bigEndian = false;
  std::string space;       // canonical teem name ("left-posterior-superior"), "" when absent
  int spaceDimension = 0;  // 0 when the header gives no world space
  // Per axis: the axis vector in `space`, or nullopt for "none" (a non-spatial axis).
  std::vector<std::optional<std::vector<double>>> spaceDirections;
  std::optional<std::vector<double>> spaceOrigin;
  std::vector<double> spacings;    // per axis, NaN where unknown; empty when absent
  std::vector<std::string> kinds;  // per axis, lower case; empty when absent
  std::string content;
  // Detached data files as written (relative to the header's folder unless absolute); empty
  // when the data follows the header in the same file.
  std::vector<std::string> dataFiles;
  int dataFileSubdim = 0;  // dimension of the block each data file holds
  std::int64_t lineSkip = 0;
  std::int64_t byteSkip = 0;  // -1: the data is the last bytes of each file

  std::size_t elementSize() const { return scalarSize(type); }
};

// Types and checks the fields of `text`. `why` gets the reason (without the path) and what to do.
bool interpretNrrdHeader(const NrrdHeaderText& text, NrrdInfo* info, std::string* why);

}  // namespace fivrs
