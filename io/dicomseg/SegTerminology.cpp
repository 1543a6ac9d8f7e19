#include "SegTerminology.h"

#include <vector>

namespace fivrs::dicomseg {
namespace {

std::vector<std::string> split(const std::string& s, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = s.find(separator, start);
    parts.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

SegCode parseCode(const std::string& text) {
  const std::vector<std::string> p = split(text, '^');
  if (p.size() < 3) return {};
  return {p[0], p[1], p[2]};
}

}  // namespace

SegTerms genericTerms() {
  const SegCode tissue{"SCT", "85756007", "Tissue"};
  return {tissue, tissue};
}

SegTerms termsFromSlicerTags(const std::string& tags) {
  SegTerms terms = genericTerms();
  static const std::string key = "TerminologyEntry:";
  for (const std::string& tag : split(tags, '|')) {
    if (tag.compare(0, key.size(), key) != 0) continue;
    const std::vector<std::string> fields = split(tag.substr(key.size()), '~');
    // fields[0] is the terminology context's name, then category and type.
    if (fields.size() < 3) break;
    const SegCode category = parseCode(fields[1]), type = parseCode(fields[2]);
    if (category.valid()) terms.category = category;
    if (type.valid()) terms.type = type;
    break;
  }
  return terms;
}

std::string slicerTagsFromTerms(const SegTerms& terms) {
  if (!terms.category.valid() || !terms.type.valid()) return {};
  auto code = [](const SegCode& c) { return c.scheme + "^" + c.value + "^" + c.meaning; };
  // Slicer's layout: context~category~type~type modifier~anatomic context~region~region modifier.
  return "TerminologyEntry:Segmentation category and type - DICOM master list~" + code(terms.category) + "~" +
         code(terms.type) + "~^^~Anatomic codes - DICOM master list~^^~^^|";
}

}  // namespace fivrs::dicomseg
