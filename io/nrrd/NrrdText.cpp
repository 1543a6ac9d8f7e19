#include "NrrdText.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <map>

namespace fivrs {

bool parseNrrdType(const std::string& spelling, ScalarType* type, std::string* why) {
  static const std::map<std::string, ScalarType> kTypes = {
      {"signed char", ScalarType::Int8},       {"int8", ScalarType::Int8},
      {"int8_t", ScalarType::Int8},            {"uchar", ScalarType::UInt8},
      {"unsigned char", ScalarType::UInt8},    {"uint8", ScalarType::UInt8},
      {"uint8_t", ScalarType::UInt8},          {"short", ScalarType::Int16},
      {"short int", ScalarType::Int16},        {"signed short", ScalarType::Int16},
      {"signed short int", ScalarType::Int16}, {"int16", ScalarType::Int16},
      {"int16_t", ScalarType::Int16},          {"ushort", ScalarType::UInt16},
      {"unsigned short", ScalarType::UInt16},  {"unsigned short int", ScalarType::UInt16},
      {"uint16", ScalarType::UInt16},          {"uint16_t", ScalarType::UInt16},
      {"int", ScalarType::Int32},              {"signed int", ScalarType::Int32},
      {"int32", ScalarType::Int32},            {"int32_t", ScalarType::Int32},
      {"uint", ScalarType::UInt32},            {"unsigned int", ScalarType::UInt32},
      {"uint32", ScalarType::UInt32},          {"uint32_t", ScalarType::UInt32},
      {"float", ScalarType::Float32},          {"double", ScalarType::Float64}};
  // Collapse runs of blanks so "unsigned  char" matches.
  std::string lowered = spelling;
  for (auto& c : lowered) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const std::vector<std::string> words = splitWords(lowered);
  std::string key;
  for (const auto& w : words) key += (key.empty() ? "" : " ") + w;
  const auto it = kTypes.find(key);
  if (it != kTypes.end()) {
    *type = it->second;
    return true;
  }
  static const char* k64[] = {"longlong", "long long", "long long int", "signed long long",
                              "signed long long int", "int64", "int64_t", "ulonglong",
                              "unsigned long long", "unsigned long long int", "uint64", "uint64_t"};
  for (const char* s : k64)
    if (key == s) {
      *why = "voxel type '" + spelling + "' (64-bit integer) is not supported; convert the file to int32 or double";
      return false;
    }
  if (key == "block") {
    *why = "voxel type 'block' (opaque records) is not an image; convert the file to a scalar type";
    return false;
  }
  *why = "unknown voxel type '" + spelling + "'; use a NRRD scalar type such as short, float or unsigned char";
  return false;
}

const char* nrrdTypeName(ScalarType type) {
  switch (type) {
    case ScalarType::UInt8: return "unsigned char";
    case ScalarType::Int8: return "signed char";
    case ScalarType::UInt16: return "unsigned short";
    case ScalarType::Int16: return "short";
    case ScalarType::UInt32: return "unsigned int";
    case ScalarType::Int32: return "int";
    case ScalarType::Float32: return "float";
    case ScalarType::Float64: return "double";
  }
  return "unsigned char";
}

std::string formatGeneral(double value, int precision) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, precision);
  return std::string(buf, r.ptr);
}

std::string nrrdFormatDouble(double value) {
  if (std::isnan(value)) return "nan";
  std::string s = formatGeneral(value, 15);
  double back = 0;
  if (!parseDouble(s, &back) || back != value) s = formatGeneral(value, 17);
  return s;
}

std::string nrrdFormatVector(const double* v, int n) {
  std::string s = "(";
  for (int i = 0; i < n; ++i) s += (i ? "," : "") + nrrdFormatDouble(v[i]);
  return s + ")";
}

bool parseDouble(const std::string& text, double* value) {
  const std::string t = trim(text);
  const char* b = t.data();
  const char* e = b + t.size();
  if (b != e && *b == '+') ++b;
  if (b == e) return false;
  const auto r = std::from_chars(b, e, *value);
  return r.ec == std::errc() && r.ptr == e;
}

bool parseInt64(const std::string& text, std::int64_t* value) {
  const std::string t = trim(text);
  const char* b = t.data();
  const char* e = b + t.size();
  if (b != e && *b == '+') ++b;
  if (b == e) return false;
  const auto r = std::from_chars(b, e, *value);
  return r.ec == std::errc() && r.ptr == e;
}

std::string nrrdEscape(const std::string& value) {
  std::string out;
  for (char c : value) {
    if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else out.push_back(c);
  }
  return out;
}

std::string nrrdUnescape(const std::string& value) {
  std::string out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (value[i] == '\\' && i + 1 < value.size() && (value[i + 1] == 'n' || value[i + 1] == '\\')) {
      out.push_back(value[i + 1] == 'n' ? '\n' : '\\');
      ++i;
    } else {
      out.push_back(value[i]);
    }
  }
  return out;
}

std::vector<std::string> splitWords(const std::string& text) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    std::size_t e = i;
    while (e < text.size() && !std::isspace(static_cast<unsigned char>(text[e]))) ++e;
    if (e > i) words.push_back(text.substr(i, e - i));
    i = e;
  }
  return words;
}

std::string trim(const std::string& text) {
  std::size_t b = 0, e = text.size();
  while (b < e && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1]))) --e;
  return text.substr(b, e - b);
}

}  // namespace fivrs
