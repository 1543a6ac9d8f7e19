#pragma once
// What a segment is, as DICOM SEG codes it (Segmented Property Category and Type, CID 7150/7151),
// taken from the terminology entry 3D Slicer keeps in a seg.nrrd's SegmentN_Tags field.
#include <string>

namespace fivrs::dicomseg {

struct SegCode {
  std::string scheme, value, meaning;  // coding scheme designator, code value, code meaning
  bool valid() const { return !scheme.empty() && !value.empty() && !meaning.empty(); }
};

struct SegTerms {
  SegCode category, type;
};

// "Tissue" (SCT 85756007) for both: what 3D Slicer and dcmqi write for a segment nobody coded.
SegTerms genericTerms();

// The category and type of Slicer's "TerminologyEntry:<context>~<scheme>^<value>^<meaning>~
// <scheme>^<value>^<meaning>~..." tag inside a `Tags` field ("key:value|key:value|"); the generic
// terms for each of the two that is absent or incomplete.
SegTerms termsFromSlicerTags(const std::string& tags);

// The Slicer `Tags` value that carries these terms ("TerminologyEntry:...|"), so a SEG saved as
// seg.nrrd keeps what its segments are; empty when neither code is complete.
std::string slicerTagsFromTerms(const SegTerms& terms);

}  // namespace fivrs::dicomseg
