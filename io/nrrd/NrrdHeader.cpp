#include "NrrdHeader.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>

namespace fivrs {

namespace {

// A header bigger than this is not a header: refuse it instead of reading a whole binary file.
constexpr std::size_t kMaxHeaderBytes = 64u << 20;
// teem's NRRD_DIM_MAX.
constexpr int kMaxDimension = 16;

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// "Space Directions" -> "spacedirections": teem accepts the older spellings without spaces
// ("datafile", "byteskip"), so fields are compared in this form.
std::string canonicalFieldName(const std::string& name) {
  std::string out;
  for (char c : name)
    if (c != ' ' && c != '\t') out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  return out;
}

// Splits "(1,0,0) none (0,1,0)" into "(1,0,0)", "none", "(0,1,0)".
bool splitVectorList(const std::string& text, std::vector<std::string>* items) {
  std::size_t i = 0;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) { ++i; continue; }
    if (text[i] == '(') {
      const std::size_t close = text.find(')', i);
      if (close == std::string::npos) return false;
      items->push_back(text.substr(i, close - i + 1));
      i = close + 1;
    } else {
      std::size_t end = i;
      while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end]))) ++end;
      items->push_back(text.substr(i, end - i));
      i = end;
    }
  }
  return true;
}

// "(1.5, 0,0)" -> {1.5, 0, 0}.
bool parseVector(const std::string& item, std::vector<double>* v) {
  if (item.size() < 2 || item.front() != '(' || item.back() != ')') return false;
  const std::string inner = item.substr(1, item.size() - 2);
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = inner.find(',', start);
    double x = 0;
    if (!parseDouble(inner.substr(start, comma == std::string::npos ? std::string::npos : comma - start), &x))
      return false;
    v->push_back(x);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return true;
}

struct SpaceName {
  const char* name;
  const char* abbreviation;
  int dimension;
};
const SpaceName kSpaces[] = {
    {"right-anterior-superior", "ras", 3},       {"left-anterior-superior", "las", 3},
    {"left-posterior-superior", "lps", 3},       {"right-anterior-superior-time", "rast", 4},
    {"left-anterior-superior-time", "last", 4},  {"left-posterior-superior-time", "lpst", 4},
    {"scanner-xyz", "", 3},                      {"scanner-xyz-time", "", 4},
    {"3d-right-handed", "", 3},                  {"3d-left-handed", "", 3},
    {"3d-right-handed-time", "", 4},             {"3d-left-handed-time", "", 4}};

// Expands the printf form "slice%03d.raw" for one index. Only one integer conversion is
// allowed: the pattern comes from an untrusted file and must never reach a real printf.
bool expandFilePattern(const std::string& pattern, long long index, std::string* out, std::string* why) {
  int conversions = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') { out->push_back(pattern[i]); continue; }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') { out->push_back('%'); ++i; continue; }
    std::size_t j = i + 1;
    const bool zeroPad = j < pattern.size() && pattern[j] == '0';
    if (zeroPad) ++j;
    int width = 0;
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j])) && width < 100)
      width = width * 10 + (pattern[j++] - '0');
    if (j >= pattern.size() || (pattern[j] != 'd' && pattern[j] != 'i' && pattern[j] != 'u')) {
      *why = "data file pattern '" + pattern + "' has a conversion other than %d/%i/%u";
      return false;
    }
    if (++conversions > 1) {
      *why = "data file pattern '" + pattern + "' has more than one % conversion";
      return false;
    }
    // The format string is built here, never taken from the file.
    char digits[128];
    std::snprintf(digits, sizeof digits, zeroPad ? "%0*lld" : "%*lld", width, index);
    out->append(digits);
    i = j;
  }
  if (conversions == 0) {
    *why = "data file pattern '" + pattern + "' has no %d to put the file number in";
    return false;
  }
  return true;
}

bool parseDataFile(const NrrdHeaderText& text, const std::string& value, NrrdInfo* info, std::string* why) {
  const std::vector<std::string> words = splitWords(value);
  if (words.empty()) {
    *why = "'data file' field is empty";
    return false;
  }
  std::int64_t subdim = 0;
  bool multi = false;
  if (words[0] == "LIST") {
    if (words.size() > 2 || (words.size() == 2 && !parseInt64(words[1], &subdim))) {
      *why = "'data file: " + value + "' is not 'LIST [<subdim>]'";
      return false;
    }
    info->dataFiles = text.dataFileList;
    multi = true;
    if (info->dataFiles.empty()) {
      *why = "'data file: LIST' is not followed by any file names";
      return false;
    }
  } else if (words.size() >= 4 && words.size() <= 5 && words[0].find('%') != std::string::npos) {
    std::int64_t lo = 0, hi = 0, step = 0;
    if (!parseInt64(words[1], &lo) || !parseInt64(words[2], &hi) || !parseInt64(words[3], &step) ||
        step == 0 || (words.size() == 5 && !parseInt64(words[4], &subdim)) || (hi - lo) / step < 0) {
      *why = "'data file: " + value + "' is not '<pattern> <min> <max> <step> [<subdim>]' with a step towards max";
      return false;
    }
    const std::int64_t count = (hi - lo) / step + 1;
    if (count > 1000000) {
      *why = "'data file: " + value + "' names more than a million files";
      return false;
    }
    for (std::int64_t n = 0; n < count; ++n) {
      std::string name;
      if (!expandFilePattern(words[0], lo + n * step, &name, why)) return false;
      info->dataFiles.push_back(name);
    }
    multi = true;
  } else {
    info->dataFiles.push_back(value);  // a single file; its name may contain spaces
  }
  // teem's default: a single file holds the whole array, the LIST and printf forms one slice
  // (dimension - 1) per file.
  if (subdim == 0) subdim = multi ? std::max(1, info->dimension - 1) : info->dimension;
  if (subdim < 1 || subdim > info->dimension) {
    *why = "'data file' subdim " + std::to_string(subdim) + " is not between 1 and the dimension " +
           std::to_string(info->dimension);
    return false;
  }
  info->dataFileSubdim = static_cast<int>(subdim);
  return true;
}

}  // namespace

const std::string* NrrdHeaderText::field(const std::string& canonicalName) const {
  for (const auto& f : fields)
    if (f.first == canonicalName) return &f.second;
  return nullptr;
}

const std::string* NrrdHeaderText::keyValue(const std::string& key) const {
  for (const auto& kv : keyValues)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

bool readNrrdHeaderText(const std::string& path, NrrdHeaderText* out, std::string* why) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) {
    *why = std::string("cannot open the file (") + std::strerror(errno) + "); check that it exists and is readable";
    return false;
  }
  // Read in chunks until the blank line that ends the header: the data after it may be gigabytes.
  std::string buf;
  std::size_t searchFrom = 0;
  char chunk[65536];
  while (true) {
    const std::size_t n = std::fread(chunk, 1, sizeof chunk, f.get());
    buf.append(chunk, n);
    if (buf.size() >= 4 && buf.compare(0, 4, "NRRD") != 0) break;  // parse reports the bad magic
    std::size_t blank = std::string::npos;
    for (std::size_t i = searchFrom; i + 1 < buf.size(); ++i) {
      if (buf[i] != '\n') continue;
      if (buf[i + 1] == '\n') { blank = i + 2; break; }
      if (buf[i + 1] == '\r' && i + 2 < buf.size() && buf[i + 2] == '\n') { blank = i + 3; break; }
    }
    if (blank != std::string::npos) return parseNrrdHeaderText(buf.data(), blank, false, out, why);
    searchFrom = buf.size() > 2 ? buf.size() - 2 : 0;
    if (n < sizeof chunk) break;  // end of file: a detached header without a trailing blank line
    if (buf.size() > kMaxHeaderBytes) {
      *why = "no blank line ends the header within 64 MiB: this is not a NRRD header";
      return false;
    }
  }
  return parseNrrdHeaderText(buf.data(), buf.size(), true, out, why);
}

bool parseNrrdHeaderText(const char* data, std::size_t size, bool atEndOfFile, NrrdHeaderText* out,
                         std::string* why) {
  *out = NrrdHeaderText();
  if (size < 8 || std::memcmp(data, "NRRD000", 7) != 0 || data[7] < '1' || data[7] > '9') {
    *why = "it does not start with the NRRD magic 'NRRD000X': this is not a NRRD file";
    return false;
  }
  out->version = data[7] - '0';
  std::size_t pos = 0;
  int lineNo = 0;
  bool inFileList = false;
  while (pos < size) {
    const char* nl = static_cast<const char*>(std::memchr(data + pos, '\n', size - pos));
    const std::size_t end = nl ? static_cast<std::size_t>(nl - data) : size;
    std::string line(data + pos, end - pos);
    pos = nl ? end + 1 : size;
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (lineNo == 1) {
      if (line.size() != 8) {
        *why = "the magic line '" + line.substr(0, 40) + "' has more than 'NRRD000X'";
        return false;
      }
      continue;
    }
    if (line.empty()) {
      out->headerBytes = pos;
      return true;
    }
    for (char c : line) {
      const auto u = static_cast<unsigned char>(c);
      if (u < 0x20 && c != '\t') {
        *why = "header line " + std::to_string(lineNo) + " contains binary bytes: the header is damaged "
               "or the file is not NRRD; re-export it";
        return false;
      }
    }
    if (line[0] == '#') continue;
    if (inFileList) {
      out->dataFileList.push_back(trim(line));
      continue;
    }
    // teem's rule: a line with ":=" is a key/value pair, whatever else it contains.
    const std::size_t kv = line.find(":=");
    if (kv != std::string::npos) {
      out->keyValues.emplace_back(line.substr(0, kv), nrrdUnescape(line.substr(kv + 2)));
      continue;
    }
    std::size_t colon = line.find(": ");
    std::string value;
    if (colon != std::string::npos) {
      value = trim(line.substr(colon + 2));
    } else if (line.back() == ':') {
      colon = line.size() - 1;
    } else {
      *why = "header line " + std::to_string(lineNo) + " ('" + line.substr(0, 60) +
             "') is neither 'field: value' nor 'key:=value'";
      return false;
    }
    const std::string name = canonicalFieldName(line.substr(0, colon));
    if (out->field(name)) {
      *why = "field '" + line.substr(0, colon) + "' appears twice; keep one";
      return false;
    }
    out->fields.emplace_back(name, value);
    if (name == "datafile" && splitWords(value).size() <= 2 && !splitWords(value).empty() &&
        splitWords(value)[0] == "LIST")
      inFileList = true;
  }
  if (!atEndOfFile) {
    *why = "the header does not end with a blank line";
    return false;
  }
  out->headerBytes = size;
  return true;
}

bool interpretNrrdHeader(const NrrdHeaderText& text, NrrdInfo* info, std::string* why) {
  *info = NrrdInfo();
  const std::string* v = text.field("type");
  if (!v) {
    *why = "the header has no 'type' field; add one, e.g. 'type: short'";
    return false;
  }
  info->typeName = *v;
  if (!parseNrrdType(*v, &info->type, why)) return false;

  std::int64_t dim = 0;
  v = text.field("dimension");
  if (!v || !parseInt64(*v, &dim) || dim < 1 || dim > kMaxDimension) {
    *why = v ? "'dimension: " + *v + "' is not a number from 1 to 16" : "the header has no 'dimension' field";
    return false;
  }
  info->dimension = static_cast<int>(dim);

  v = text.field("sizes");
  if (!v) {
    *why = "the header has no 'sizes' field, so the array shape is unknown; add 'sizes: <n0> <n1> ...'";
    return false;
  }
  const auto sizeWords = splitWords(*v);
  if (static_cast<int>(sizeWords.size()) != info->dimension) {
    *why = "'sizes: " + *v + "' has " + std::to_string(sizeWords.size()) + " numbers but 'dimension' is " +
           std::to_string(info->dimension);
    return false;
  }
  for (const auto& w : sizeWords) {
    std::int64_t s = 0;
    if (!parseInt64(w, &s) || s < 1) {
      *why = "'sizes: " + *v + "' has '" + w + "', which is not a positive whole number";
      return false;
    }
    info->sizes.push_back(static_cast<std::uint64_t>(s));
  }

  v = text.field("encoding");
  const std::string enc = v ? lower(*v) : "";
  if (enc == "raw") info->encoding = NrrdEncoding::Raw;
  else if (enc == "gzip" || enc == "gz") info->encoding = NrrdEncoding::Gzip;
  else if (enc == "bzip2" || enc == "bz2") info->encoding = NrrdEncoding::Bzip2;
  else if (enc == "ascii" || enc == "text" || enc == "txt") info->encoding = NrrdEncoding::Ascii;
  else if (enc == "hex") info->encoding = NrrdEncoding::Hex;
  else {
    *why = v ? "encoding '" + *v + "' is not supported (raw, gzip, bzip2, ascii, hex are)"
             : "the header has no 'encoding' field; add e.g. 'encoding: raw'";
    return false;
  }

  v = text.field("endian");
  if (v) {
    const std::string e = lower(*v);
    if (e != "little" && e != "big") {
      *why = "'endian: " + *v + "' is neither little nor big";
      return false;
    }
    info->bigEndian = e == "big";
  }  // no endian field: teem writes none for 1-byte types; assume little for the rest

  if ((v = text.field("space"))) {
    const std::string s = lower(*v);
    for (const auto& sp : kSpaces)
      if (s == sp.name || (sp.abbreviation[0] && s == sp.abbreviation)) {
        info->space = sp.name;
        info->spaceDimension = sp.dimension;
      }
    if (info->space.empty()) {
      *why = "'space: " + *v + "' is not a NRRD space (e.g. left-posterior-superior)";
      return false;
    }
  }
  if ((v = text.field("spacedimension"))) {
    std::int64_t sd = 0;
    if (!parseInt64(*v, &sd) || sd < 1 || sd > 8 || (info->spaceDimension && sd != info->spaceDimension)) {
      *why = "'space dimension: " + *v + "' is not a small number matching 'space'";
      return false;
    }
    info->spaceDimension = static_cast<int>(sd);
  }

  if ((v = text.field("spacedirections"))) {
    std::vector<std::string> items;
    if (!info->spaceDimension || !splitVectorList(*v, &items) ||
        static_cast<int>(items.size()) != info->dimension) {
      *why = info->spaceDimension ? "'space directions' must give one '(x,y,z)' or 'none' per axis ("
                                        + std::to_string(info->dimension) + " axes)"
                                  : "'space directions' needs a 'space' field saying which frame they are in";
      return false;
    }
    for (const auto& item : items) {
      if (lower(item) == "none") {
        info->spaceDirections.emplace_back(std::nullopt);
        continue;
      }
      std::vector<double> d;
      if (!parseVector(item, &d) || static_cast<int>(d.size()) != info->spaceDimension) {
        *why = "space direction '" + item + "' is not a vector of " + std::to_string(info->spaceDimension) + " numbers";
        return false;
      }
      info->spaceDirections.emplace_back(d);
    }
  }
  if ((v = text.field("spaceorigin"))) {
    std::vector<double> o;
    if (!info->spaceDimension || !parseVector(trim(*v), &o) || static_cast<int>(o.size()) != info->spaceDimension) {
      *why = "'space origin: " + *v + "' is not a vector matching the space dimension";
      return false;
    }
    info->spaceOrigin = o;
  }
  if ((v = text.field("spacings"))) {
    const auto words = splitWords(*v);
    if (static_cast<int>(words.size()) != info->dimension) {
      *why = "'spacings: " + *v + "' must give one number (or nan) per axis";
      return false;
    }
    for (const auto& w : words) {
      double s = 0;
      if (!parseDouble(w, &s)) {
        *why = "'spacings: " + *v + "' has '" + w + "', which is not a number";
        return false;
      }
      info->spacings.push_back(s);
    }
  }
  if ((v = text.field("kinds"))) {
    for (const auto& w : splitWords(*v)) info->kinds.push_back(lower(w));
    if (static_cast<int>(info->kinds.size()) != info->dimension) {
      *why = "'kinds: " + *v + "' must give one kind per axis";
      return false;
    }
  }
  if ((v = text.field("content"))) info->content = *v;

  if ((v = text.field("lineskip")) && (!parseInt64(*v, &info->lineSkip) || info->lineSkip < 0)) {
    *why = "'line skip: " + *v + "' is not a whole number >= 0";
    return false;
  }
  if ((v = text.field("byteskip")) && (!parseInt64(*v, &info->byteSkip) || info->byteSkip < -1)) {
    *why = "'byte skip: " + *v + "' is invalid: only -1 (data at the end of the file) or a count >= 0 is allowed";
    return false;
  }
  if (info->byteSkip == -1 && (info->encoding == NrrdEncoding::Ascii || info->encoding == NrrdEncoding::Hex)) {
    *why = "'byte skip: -1' cannot be used with text (ascii/hex) encodings";
    return false;
  }
  if ((v = text.field("datafile")) && !parseDataFile(text, *v, info, why)) return false;
  return true;
}

}  // namespace fivrs
