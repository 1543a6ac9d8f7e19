#pragma once
// Text conventions of NRRD headers: type spellings, locale-free number parsing and printing
// (Qt sets the C locale from the environment, so printf/strtod could use decimal commas), and
// key:=value escaping.
#include <cstdint>
#include <string>
#include <vector>

#include "core/Volume.h"

namespace fivrs {

// The NRRD spelling teem writes for a scalar type: "unsigned char", "short", "float"...
const char* nrrdTypeName(ScalarType type);
// Parses every NRRD spelling of a type ("uchar", "unsigned char", "uint8", "uint8_t"...).
// Returns false for unknown or unsupported spellings and says which in `why`.
bool parseNrrdType(const std::string& spelling, ScalarType* type, std::string* why);

// A double as teem writes it: %.15g when that reads back exactly, else %.17g. Locale-free.
std::string nrrdFormatDouble(double value);
// %g with `precision` significant digits, locale-free (3D Slicer writes colours with 6).
std::string formatGeneral(double value, int precision);
// "(x,y,z)" with nrrdFormatDouble components.
std::string nrrdFormatVector(const double* v, int n);
// Locale-free number parsing that also accepts a leading '+'; false unless all of `text` is a number.
bool parseDouble(const std::string& text, double* value);
bool parseInt64(const std::string& text, std::int64_t* value);
// key:=value escaping: newline <-> "\n", backslash <-> "\\".
std::string nrrdEscape(const std::string& value);
std::string nrrdUnescape(const std::string& value);
// Whitespace-separated words of `text`.
std::vector<std::string> splitWords(const std::string& text);
std::string trim(const std::string& text);

}  // namespace fivrs
