#pragma once
// Small typed accessors over DCMTK items, shared by the header scanner and the enhanced
// multi-frame reader. Internal to io/dicom (it is the only header here that includes DCMTK).
#include <cstdlib>
#include <string>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcelem.h>
#include <dcmtk/dcmdata/dcitem.h>

namespace fivrs::dicom {

// Whole value of a string attribute (all values, backslash separated), trimmed; "" if absent.
inline std::string getString(DcmItem& item, const DcmTagKey& tag) {
  OFString v;
  if (item.findAndGetOFStringArray(tag, v).bad()) return {};
  std::string s(v.c_str());
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// Value `index` of a numeric attribute (DS/IS strings or binary US/SS/UL/SL/FL/FD). The element
// is looked up once; each value representation answers only its own getter.
inline bool getNumber(DcmItem& item, const DcmTagKey& tag, unsigned long index, double* out) {
  DcmElement* e = nullptr;
  if (item.findAndGetElement(tag, e).bad() || !e) return false;
  Float64 f = 0;
  if (e->getFloat64(f, index).good()) return *out = f, true;
  Sint32 s32 = 0;
  if (e->getSint32(s32, index).good()) return *out = s32, true;
  Uint16 u16 = 0;
  if (e->getUint16(u16, index).good()) return *out = u16, true;
  Sint16 s16 = 0;
  if (e->getSint16(s16, index).good()) return *out = s16, true;
  Uint32 u32 = 0;
  if (e->getUint32(u32, index).good()) return *out = u32, true;
  return false;
}

// The number the text of value 0 spells (IS/DS strings; binary values as DCMTK prints them).
inline bool numberFromText(DcmItem& item, const DcmTagKey& tag, double* out) {
  DcmElement* e = nullptr;
  OFString text;
  if (item.findAndGetElement(tag, e).bad() || !e || e->getOFString(text, 0).bad()) return false;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return false;
  *out = v;
  return true;
}

// Saturates at the int range: a lying header ("NumberOfFrames 99999999999") must neither wrap
// (DCMTK's 32-bit IS conversion does) nor make the conversion undefined.
inline int getInt(DcmItem& item, const DcmTagKey& tag, int fallback) {
  double v = 0;
  if (!numberFromText(item, tag, &v) && !getNumber(item, tag, 0, &v)) return fallback;
  if (!(v == v)) return fallback;
  if (v >= 2147483647.0) return 2147483647;
  if (v <= -2147483648.0) return -2147483647 - 1;
  return static_cast<int>(v);
}

// Reads `n` numbers of one attribute; false unless all n are present and finite.
template <typename Array> bool getNumbers(DcmItem& item, const DcmTagKey& tag, Array* out) {
  for (unsigned long i = 0; i < out->size(); ++i) {
    double v = 0;
    if (!getNumber(item, tag, i, &v) || !(v == v) || v > 1e30 || v < -1e30) return false;
    (*out)[i] = v;
  }
  return true;
}

// First item of a sequence attribute, or null.
inline DcmItem* firstItem(DcmItem& parent, const DcmTagKey& sequence) {
  DcmItem* item = nullptr;
  if (parent.findAndGetSequenceItem(sequence, item, 0).bad()) return nullptr;
  return item;
}

}  // namespace fivrs::dicom
